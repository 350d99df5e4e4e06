# yaml-language-server: $schema=../tubenet-design.schema.json
# A symmetric radial network (paper Fig. 5e; docs/radial.md): 24 spokes
# between two seal circles, fed by a ring manifold by the outer seal. Equal
# sheets: each spoke contracts the circle at its radius by lambda = W_eff/W,
# and the sheet rises into a cone of apex angle 2 arcsin(lambda), tending to
# 2 arcsin(2/pi) = 79.1 deg at high P*.
format: 1
name: radial-cone
description: 24 spokes of 15 deg, 40 to 150 mm, equal TPU-nylon 90 um sheets.
sheets:
  recto: tpu-nylon-90
  verso: tpu-nylon-90
network:
  layout: radial
  inner_radius: "40 mm"
  outer_radius: "150 mm"
  spokes: 24
  seam_width: "1 mm"
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures:
  values: ["20 kPa", "50 kPa", "100 kPa"]
