# expect: 1 no equilibrium found: the chain's stiffness is singular at this pressure
load designs/graded-widths.yaml -p 900MPa -f 1N
