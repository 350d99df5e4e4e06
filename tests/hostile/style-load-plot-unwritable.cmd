# expect: 1 /missing/l.svg: cannot write the plot: No such file or directory
load designs/alternating-lifter.yaml -p 50kPa -f 1N --plot {tmp}/missing/l.svg
