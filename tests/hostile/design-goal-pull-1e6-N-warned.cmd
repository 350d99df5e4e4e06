# expect: 0 warning: targets[1] (under load): at 1e+06 N (pull) the chain is pulled straight
design tests/hostile/data/goal-pull-1e6-N.yaml -o {tmp}/d.yaml
