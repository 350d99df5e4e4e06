# expect: 2 --plot and --plot-3d both name
predict designs/finger.yaml -p 20kPa --plot {tmp}/p.svg --plot-3d {tmp}/p.svg
# absent: p.svg
