# expect: 2 10000000 forces asked; one run solves at most 10000
load designs/alternating-lifter.yaml -p 50kPa --force-range 0N:10N:10000000
