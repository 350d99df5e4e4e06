# yaml-language-server: $schema=../tubenet-design.schema.json
# Solved by `tubenet design` from designs/goals/lifter.yaml (173 candidates).
# stroke: shrink_ratio at 60 kPa: wanted 0.7 ± 0.01; achieved 0.6977; margin 0.00766
# under load: load at 60 kPa: wanted span 140 mm ± 1 % (pull, 2 N); achieved 139.5 mm; margin 0.8534 mm
# Goal: a lifter whose stroke is set by intent. Inflated to 60 kPa it must
# shrink to 70 % of its flat length (L/L0 = 0.7, a 30 % stroke), and keep
# its span within 1 % of 140 mm while it pulls a 2 N load (`tubenet load`,
# pull case). The tube width and the alternation period are free;
# `tubenet design` picks them:
#   tubenet design designs/goals/lifter.yaml -o designs/lifter.yaml
# After contact the stroke plateaus (Supp. G): for the solved design the rod
# model with contact gives L/L0 = 0.510 at 266 kPa, first contact at 270 kPa,
# then 0.513 at 332 kPa and 0.534 at 1 MPa (the junction angles fall once
# the neighbours push back), so pressure beyond contact buys no more stroke.
format: 1
name: lifter
description: Alternating lifter (paper Fig. 5a) with a 30 % stroke at 60 kPa.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet100:
    material: pet-100
    measured_stiffness: "5 mN*m"
network:
  length: "200 mm"
  seam_width: "1 mm"
  tubes: {count: 12, width: "16.25 mm"}
  stiffening:
    patch: pet100
    faces: {alternate: 2, start: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  values: ["20 kPa", "60 kPa"]
targets:
  - name: stroke
    pressure: "60 kPa"
    shrink_ratio: 0.7
    tolerance: 0.01
  - name: under load
    pressure: "60 kPa"
    load: {case: pull, force: "2 N", span: "140 mm"}
    tolerance: "1 %"
