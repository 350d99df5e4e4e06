# expect: 14:7 network.extra_seams[0]: trapped air pocket at (60.7, 12.5) mm, area 3543.2 mm², cut off from the inlet: tube 0 and part of tube 1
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
  # a weld straight across tube 1 closes it off from the inlet
  extra_seams:
    - from: ["75 mm", "15 mm"]
      to: ["75 mm", "30 mm"]
pressures:
  values: ["20 kPa"]
