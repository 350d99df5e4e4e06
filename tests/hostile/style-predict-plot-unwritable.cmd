# expect: 1 /missing/x.png: cannot write the plot: No such file or directory
predict designs/finger.yaml --plot {tmp}/missing/x.png
