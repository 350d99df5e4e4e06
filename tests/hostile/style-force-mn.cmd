# expect: 2 did you mean 'mN'?
load designs/alternating-lifter.yaml -p 50kPa -f 3mn
