# expect: 2 the format comes from the extension: the plot is written as .svg or .png
section --ratio 2 --p-star 1 --plot {tmp}/p.xyz
# absent: p.xyz
