# expect: 1 nope.yaml: cannot read the design file: No such file or directory
load {tmp}/nope.yaml -p 50kPa -f 1N
