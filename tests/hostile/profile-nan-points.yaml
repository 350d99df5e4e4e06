# expect: 1 targets[0].profile.points[0]: point 0 is [nan, 0.0]: every point needs finite x and y
# Goal: a J-shaped finger (a straight 25 mm shank, then a 200 deg hook of
# 15 mm radius) at 40 kPa, fitted by the width of each of its 12 tubes:
# narrow tubes stay nearly straight (small P* = P W^3 / B+), wide ones curl.
# The profile is compared after the best rigid alignment; the tolerance is
# on the RMS distance. This is also the speed benchmark (bench/design_bench.py):
#   tubenet design designs/goals/j-finger.yaml -o designs/j-finger.yaml
format: 1
name: j-finger
description: Twelve graded tubes curling into a J at 40 kPa.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet100:
    material: pet-100
    measured_stiffness: "5 mN*m"
network:
  length: "250 mm"
  seam_width: "1 mm"
  tubes:
    width:
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
      - {between: ["3 mm", "16 mm"]}
  stiffening: {patch: pet100, faces: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  values: ["20 kPa", "40 kPa"]
targets:
  - name: J profile
    pressure: "40 kPa"
    profile:
      units: mm
      points:
        [
          [.nan, 0.0], [.inf, 0.0], [10.0, 0.0], [15.0, 0.0], [20.0, 0.0], [25.0, 0.0],
          [27.6, 0.2], [30.1, 0.9], [32.5, 2.0], [34.6, 3.5], [36.5, 5.4], [38.0, 7.5],
          [39.1, 9.9], [39.8, 12.4], [40.0, 15.0], [39.8, 17.6], [39.1, 20.1], [38.0, 22.5],
          [36.5, 24.6], [34.6, 26.5], [32.5, 28.0], [30.1, 29.1], [27.6, 29.8], [25.0, 30.0],
          [22.4, 29.8], [19.9, 29.1]
        ]
    tolerance: "1.5 mm"
