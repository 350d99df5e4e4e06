# expect: 1 targets[0].profile.points[0]: point 0 is [nan, 0.0]
design tests/hostile/profile-nan-points.yaml -o {tmp}/d.yaml
# absent: d.yaml
