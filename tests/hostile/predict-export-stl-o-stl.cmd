# expect: 2 a .stl name promises STL, but the output is a .json, a .csv or a .txt file
predict designs/finger.yaml -p 20kPa --export {tmp}/s.stl -o {tmp}/s.stl
# absent: s.stl
