# expect: 1 network.manifold.span: the manifold (90 deg) does not reach spokes
format: 1
name: hostile-radial
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  manifold: {width: "4 mm", span: "90 deg"}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
