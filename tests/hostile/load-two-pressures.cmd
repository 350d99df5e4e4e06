# expect: 2 one pressure per run (got 50kPa, 60kPa)
load designs/alternating-lifter.yaml -p 50kPa -p 60kPa -f 1N
