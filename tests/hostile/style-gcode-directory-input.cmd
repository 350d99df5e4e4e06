# expect: 1 tests/hostile: cannot read the design file: Is a directory
gcode tests/hostile
