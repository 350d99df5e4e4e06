# expect: 2 --export writes one shape: give exactly one --pressure (got 2 pressures)
predict designs/finger.yaml -p 20kPa -p 40kPa --export {tmp}/s.glb --plot {tmp}/p.svg -o {tmp}/o.json
# absent: p.svg
# absent: s.glb
# absent: o.json
