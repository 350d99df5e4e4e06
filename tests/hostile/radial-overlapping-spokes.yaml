# expect: 1 network.spoke_angle: the spokes overlap: 96 x 4 deg = 384 deg
format: 1
name: hostile-radial
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  spoke_angle: "4 deg"
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
