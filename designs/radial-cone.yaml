# yaml-language-server: $schema=../tubenet-design.schema.json
# A symmetric radial network (paper Fig. 5e; docs/radial.md): 96 spokes of
# 3.75 deg between two seal circles, fed by a ring manifold by the outer seal.
# Equal sheets: each spoke contracts the circle at its radius by
# lambda = W_eff/W, and the sheet rises into a cone of apex angle
# 2 arcsin(lambda) (tending to 2 arcsin(2/pi) = 79.1 deg at high P*).
# Spokes widen outwards (W = rho dtheta - seam), so P* and the contraction
# grow with rho: the meridian curves.
# Predicted by the model (tubenet predict, rod contact model; the spokes do
# not touch): at 100 kPa an apex angle of 80.0 deg (the cone through the two
# seal circles; the local angle runs from 153 deg near the inner seal, where
# P* is about 11, to 64 deg at the outer one, P* about 1500), height 88.5 mm,
# base radius 116.2 mm; at 50 kPa 89.3 deg, at 20 kPa 107.4 deg.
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
