# yaml-language-server: $schema=../tubenet-design.schema.json
# An alternating radial network (paper Fig. 5e; docs/radial.md): 96 spokes of
# 3.75 deg between two seal circles, fed by a ring manifold by the outer seal.
# Equal sheets, PET patches on the recto of two spokes, then on the verso of
# the next two: the curls cancel over a period of 4 spokes and the circle at
# each radius contracts by the chain's L/L0 over that period,
# lambda = (W_eff/(2W)) sin(2 phi)/sin(phi), below W_eff/W: a smaller apex
# than the symmetric radial-cone.yaml.
# Spokes widen outwards (W = rho dtheta - seam), so P* and the contraction
# grow with rho: the meridian curves.
# Predicted by the model (tubenet predict, rod contact model; the spokes do
# not touch): at 100 kPa an apex angle of 57.4 deg (the cone through the two
# seal circles; the local angle runs from 170 deg near the inner seal to
# 3 deg where lambda falls fastest), height 90.6 mm, base radius 91.6 mm;
# at 50 kPa 84.4 deg (radial-cone.yaml: 89.3), at 20 kPa 124.6 deg.
format: 1
name: radial-cone-alternating
description: the radial-cone spokes with PET 100 um patches alternating every 2 spokes.
sheets:
  recto: tpu-nylon-90
  verso: tpu-nylon-90
patches:
  pet100: {material: pet-100, margin: "0.5 mm"}  # patches reach the inner end of every spoke
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  seam_width: "1 mm"
  manifold: {width: "4 mm"}
  stiffening:
    patch: pet100
    faces: {alternate: 2, start: recto}
inlet: {connector: luer-3/32}
pressures:
  values: ["20 kPa", "50 kPa", "100 kPa"]
