# expect: 1 network.hub: the hub ring (1.00 mm clear) is narrower than the iron tip
format: 1
name: hostile-radial
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  hub: "1 mm"
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
