# expect: 10:5 network.tubes: tube widths must be positive
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  length: "150 mm"
  tubes:
    count: 4
    width: "0 mm"
pressures:
  values: ["20 kPa"]
