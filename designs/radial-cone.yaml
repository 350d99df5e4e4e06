# yaml-language-server: $schema=../tubenet-design.schema.json
# A symmetric radial network (paper Fig. 5e; docs/radial.md): 96 spokes of
# 3.75 deg between two seal circles, fed by a ring manifold by the outer seal.
# Equal sheets: each spoke contracts the circle at its radius by
# lambda = W_eff/W, and the sheet rises into a cone of apex angle
# 2 arcsin(lambda) (tending to 2 arcsin(2/pi) = 79.1 deg at high P*).
# Spokes widen outwards (W = rho dtheta - seam), so P* and the contraction
# grow with rho: the meridian curves.
# Predicted (tubenet predict, rod contact model, this version): at 50 kPa
# apex 112.4 deg (the cone through the two seal circles; local 94.6..177.3
# deg), height 90.3 mm, base radius 103.0 mm.
format: 1
name: radial-cone
description: 96 spokes of 3.75 deg, 42 to 160 mm, equal TPU-nylon 90 um sheets.
sheets:
  recto: tpu-nylon-90
  verso: tpu-nylon-90
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  seam_width: "1 mm"
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures:
  values: ["20 kPa", "50 kPa", "100 kPa"]
