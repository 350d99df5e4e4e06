# expect: 12:23 network.stiffening.patch: unknown patch 'mylar' (patches: none defined)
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
  stiffening: {patch: mylar}
pressures:
  values: ["20 kPa"]
