# expect: 0 note: from F = 2.5e+05 N the chain is straight
load designs/alternating-lifter.yaml -p 50kPa --force-range 0N:1e6N:5 --json
