# expect: 1 /proc/p.svg: cannot write the preview:
gcode designs/finger.yaml -o {tmp}/o.gcode --preview /proc/p.svg
# absent: o.gcode
