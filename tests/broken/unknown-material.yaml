# expect: 6:21 sheets.verso.material: unknown material 'tpu-nylon-16'; did you mean tpu-nylon-160
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: {material: tpu-nylon-16}
network:
  length: "150 mm"
  tubes:
    count: 4
    width: "15 mm"
pressures:
  values: ["20 kPa"]
