# expect: 2 is the input GOAL_FILE: tubenet never writes over an input file
design {tmp}/goal.yaml -o {tmp}/goal.yaml
# copy: designs/goals/lifter.yaml goal.yaml
# unchanged: goal.yaml
