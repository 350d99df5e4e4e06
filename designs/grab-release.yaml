# yaml-language-server: $schema=../tubenet-design.schema.json
# The grab-and-release gripper (paper Fig. 3d inset): driven past the contact
# pressure, neighbouring tubes touch, the junction angle drops and the
# network uncurls, releasing what it grabbed at lower pressure.
# Neighbours first touch at 129.4 kPa (P* = 103.5). Beyond it the wall of
# each neighbour pushes the junction back (the counter-torque of the paper's
# contact model): in the rod model with contact (default) the junction angle
# peaks at 48.9 deg at 132 kPa and falls to 43.2 deg at 400 kPa (55.9 deg for
# a free tube), so the curl the tubes take, 2 sin(phi)/W_eff, peaks at
# 98.1 1/m and falls to 93.2 1/m: grab, then release. Eight 20 mm tubes pass
# a full turn from 15.35 kPa, so the network itself is rolled up at these
# pressures and its rolled mean curvature stays at 67.2-67.8 1/m (self_contact
# in the JSON). The seams stiffen with contact (K seam 18.9 N*m/rad/m at
# 400 kPa, 3.2 without). The paper's reduced model: `--contact-model reduced`.
# opening_turn_deg in the JSON: the seam turn at which a torque breaks the
# contact.
format: 1
name: grab-release
description: Eight 20 mm tubes, PET 100 um patches, swept through contact.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet100:
    material: pet-100
    measured_stiffness: "10 mN*m"     # B+/B- = 25 on tpu-nylon-160 (paper Supp. B)
network:
  length: "220 mm"
  seam_width: "1 mm"
  tubes: {count: 8, width: "20 mm"}
  stiffening: {patch: pet100, faces: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  sweep: {from: "5 kPa", to: "400 kPa", steps: 16, spacing: log}
