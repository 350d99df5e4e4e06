# expect: 2 a .png name promises PNG, but the SVG is an .svg file
svg designs/finger.yaml -o {tmp}/o.png
# absent: o.png
