# expect: 1 pressures: 100001 pressures: one run predicts at most 100000
# A finger (paper Fig. 4 gripper, Supp. G "finger-like part"): straight 10 mm
# tubes with a PET patch on the recto of every tube, so it curls towards the
# verso as it inflates. `tubenet load --case cantilever` clamps its first tube
# and loads the fingertip; the patch's `areal_density` (PET 1390 kg/m3 x
# 125 um) and the library's sheet densities give its self-weight.
format: 1
name: finger
description: Seven 10 mm tubes, PET 125 um patches on the recto, a gripper finger.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet125:
    material: pet-125
    measured_stiffness: "6 mN*m"
    areal_density: "174 g/m2"
network:
  length: "120 mm"
  seam_width: "1 mm"
  tubes: {count: 7, width: "10 mm"}
  stiffening: {patch: pet125, faces: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  values: ["2 kPa"]
  sweep: {from: "1 kPa", to: "11 kPa", steps: 100000}
