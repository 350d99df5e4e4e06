# expect: 2 is the input DESIGN_FILE: tubenet never writes over an input file
svg {tmp}/x.svg -o {tmp}/x.svg
# copy: designs/finger.yaml x.svg
# unchanged: x.svg
