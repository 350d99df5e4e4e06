# expect: 2 is the input DESIGN_FILE: tubenet never writes over an input file
predict {tmp}/x.txt -o {tmp}/x.txt
# copy: designs/finger.yaml x.txt
# unchanged: x.txt
