# expect: 1 network.spokes: the 150 spokes leave a 0.76 mm channel at their inner end
format: 1
name: hostile-radial
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 150
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
