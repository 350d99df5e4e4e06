# expect: 1 targets[0].cone_angle: a cone_angle target needs `network.layout: radial`
format: 1
name: hostile
sheets: {recto: tpu-nylon-250, verso: tpu-nylon-160}
network:
  length: "150 mm"
  tubes: {count: 3, width: "15 mm"}
pressures: {values: ["20 kPa"]}
targets:
  - {pressure: "20 kPa", cone_angle: "80 deg", tolerance: "1 deg"}
