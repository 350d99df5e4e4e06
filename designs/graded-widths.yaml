# yaml-language-server: $schema=../tubenet-design.schema.json
# Curvature graded along the network by the tube widths (paper Fig. 5c(ii)):
# at one pressure, wider tubes reach a larger P* = P W^3 / B+ and turn more.
# Also shows the less common keys: a width list, a face list, an explicit
# patch material, a weld fin outside the air region, a linear sweep and
# explicit rig placement, leads and overlaps.
format: 1
name: graded-widths
description: Six tubes from 8 to 18 mm wide, PET patches on the recto, the last two on the verso.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet:
    youngs_modulus: "4 GPa"         # explicit material instead of a library name
    poisson_ratio: 0.38
    thickness: "125 um"
    margin: "1 mm"
network:
  length: "200 mm"
  seam_width: "1 mm"
  min_channel: "2.5 mm"
  tubes:
    width: ["8 mm", "10 mm", "12 mm", "14 mm", "16 mm", "18 mm"]
  stiffening:
    patch: pet
    faces: [recto, recto, recto, recto, verso, verso]
  extra_seams:                      # a fin welded below the first seam, to hold the part
    - from: ["20 mm", "-6 mm"]
      to: ["180 mm", "-6 mm"]
inlet: {connector: luer-3/32, side: right}
pressures:
  sweep: {from: "10 kPa", to: "80 kPa", steps: 8, spacing: linear}
rig:
  seam_speed: "300 mm/min"
  travel_speed: "2400 mm/min"
  plunge_speed: "200 mm/min"
  temperature: "450 C"
  weight: "300 g"
  travel_height: "4 mm"
  seal_height: "0 mm"
  dwell: "0.5 s"
  overlap: "1.5 mm"
  lead: "3 mm"
  tip_diameter: "1.6 mm"
  bed_size: ["800 mm", "750 mm"]
  origin: ["40 mm", "30 mm"]
  temperature_control: station
