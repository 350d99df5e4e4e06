# expect: 11:20 network.zones[0].pitch_angle: pitch angle 85.0 deg is outside -80..80 deg
format: 1
name: broken
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  zones:
    - name: a
      tubes: {count: 3, width: "15 mm"}
      pitch_angle: "85 deg"
  length: "200 mm"
pressures:
  values: ["20 kPa"]
