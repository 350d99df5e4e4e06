# expect: 11:12 network.tubes.width: expected a length with its unit
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  length: "150 mm"
  tubes:
    count: 4
    width: 15
pressures:
  values: ["20 kPa"]
