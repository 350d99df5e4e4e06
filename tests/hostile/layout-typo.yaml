# expect: 1 network.layout: unknown layout 'radiall'
format: 1
name: hostile
sheets: {recto: tpu-nylon-250, verso: tpu-nylon-160}
network:
  layout: radiall
  length: "150 mm"
  tubes: {count: 3, width: "15 mm"}
pressures: {values: ["20 kPa"]}
