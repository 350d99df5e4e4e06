# expect: 8:3 network.lenght: unknown key; did you mean 'length'?
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  lenght: "150 mm"
  tubes:
    count: 4
    width: "15 mm"
pressures:
  values: ["20 kPa"]
