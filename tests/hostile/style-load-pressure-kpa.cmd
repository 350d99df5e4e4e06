# expect: 2 did you mean 'kPa'?
load designs/alternating-lifter.yaml -p 50kpa -f 1N
