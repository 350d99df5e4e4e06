# expect: 1 network.spokes: the 150 spokes leave a
gcode tests/hostile/radial-narrow-spokes.yaml -o /dev/null
