# expect: 1 /missing/x.gcode: cannot write the G-code: No such file or directory
gcode designs/finger.yaml -o {tmp}/missing/x.gcode
