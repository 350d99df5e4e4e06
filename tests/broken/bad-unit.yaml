# expect: 15:15 rig.seam_speed: unknown unit 'mm/h' for a speed
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  length: "150 mm"
  tubes:
    count: 4
    width: "15 mm"
pressures:
  values: ["20 kPa"]
rig:
  seam_speed: "300 mm/h"
