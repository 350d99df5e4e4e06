# expect: 0 note: from F = 1e+06 N the chain is straight
load designs/alternating-lifter.yaml -p 50kPa -f 1e6N
