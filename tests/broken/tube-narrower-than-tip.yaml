# expect: 10:5 network.tubes: tubes 0-3: width 2 mm leaves less than the iron tip (1.6 mm)
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  length: "150 mm"
  tubes:
    count: 4
    width: "2 mm"
pressures:
  values: ["20 kPa"]
