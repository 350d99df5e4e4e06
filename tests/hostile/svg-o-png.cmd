# expect: 2 a .png name promises PNG, but the SVG is written as .svg
svg designs/finger.yaml -o {tmp}/o.png
# absent: o.png
