# tubenet design, format 1. Every dimensional value carries its unit:
#   lengths "15 mm" "0.2 in" "160 um" | pressures "80 kPa" "1.2 bar" "12 psi"
#   stiffness "4 mN*m" | modulus "4 GPa" | mass "300 g" | speed "300 mm/min"
#   angle "30 deg" | time "0.5 s" | temperature "450 C"
# Check it with `tubenet validate {file}`. For checks as you type, write the
# schema once (`tubenet schema -o tubenet-design.schema.json`) and start the
# file with `# yaml-language-server: $schema=tubenet-design.schema.json`.
format: 1
name: {name}
description: A starter network of 10 tubes with a stiffening patch on every tube.

# The two welded sheets. recto = top sheet, facing the iron (and you, in the
# SVG); verso = bottom sheet, on the bed. Give a library name (`tubenet
# materials`) or properties: {{bending_stiffness, thickness}} or
# {{youngs_modulus, poisson_ratio, thickness}}. Thickness enables the
# slenderness check. Your own measured sheets (`tubenet measure ribbon` or
# `cantilever` writes the entry) go under `materials:` (or in a file named by
# `materials_file: my-sheets.yaml`) and are then used by name:
# materials:
#   my-roll:
#     bending_stiffness: "0.4 mN*m"
#     uncertainty: "10 %"
#     thickness: "160 um"
#     weldable: true
#     source: tubenet measure ribbon, 15 Dec
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160

# Stiffening patches glued on one face after welding. Their B (sheet + patch)
# is computed as a bonded laminate; a measured value overrides it.
patches:
  mylar:
    material: pet-100
    margin: "1.5 mm"              # inset of the patch from the seams
    # measured_stiffness: "10 mN*m"
    # areal_density: "139 g/m2"   # mass per area (self-weight in `tubenet load`)

network:
  length: "150 mm"                # along the tubes; keep it over 10 tube widths
  seam_width: "1 mm"
  connection: serpentine          # serpentine (arches at alternating ends) or manifold
  tubes:
    count: 10
    width: "12 mm"                # or a list ["12 mm", "10 mm", ...] or repeat: [...]
  pitch_angle: "0 deg"            # tubes at an angle to the edge make a helix
  stiffening:
    patch: mylar
    faces: recto                  # recto | verso | none | [recto, verso, ...] | {{alternate: 3}}
  # zones:                        # instead of tubes/pitch_angle/stiffening:
  #   - name: muscle
  #     tubes: {{count: 6, width: "6 mm"}}
  #     pitch_angle: "20 deg"
  #     stiffening: {{patch: mylar, faces: recto}}

inlet:
  connector: luer-3/32            # luer-3/32, luer-1/8 or custom (then give width)
  side: right                     # the end of the network where the inlet is

pressures:                        # gauge pressures to predict
  values: ["10 kPa", "20 kPa"]
  sweep: {{from: "5 kPa", to: "25 kPa", steps: 5, spacing: log}}

rig:                              # the soldering rig (paper Supp. B defaults)
  seam_speed: "300 mm/min"
  travel_speed: "3000 mm/min"
  temperature: "450 C"
  weight: "300 g"                 # iron + clamp + weights on the free rail
  travel_height: "5 mm"
  seal_height: "0 mm"
  park_height: "30 mm"            # prompts and the end wait here, well above the sheets
  dwell: "0.5 s"                  # pause at the start of each seam
  passes: 1
  tip_diameter: "1.6 mm"
  bed_size: ["800 mm", "750 mm"]
  origin: ["10 mm", "10 mm"]      # where the design's (0, 0), the zero mark, sits on the bed
  zero: by-hand                   # by-hand: cold tip on the zero mark; homed: G28 + jog, no origin
  temperature_control: station    # station (set by hand) or firmware (M568)
  heater_limit: "285 C"           # firmware only: the board's M143 limit (RRF 3.3 default)
