# expect: 2 a .stl name promises STL, but the output is written as .json, .csv or .txt
predict designs/finger.yaml -p 20kPa --export {tmp}/s.stl -o {tmp}/s.stl
# absent: s.stl
