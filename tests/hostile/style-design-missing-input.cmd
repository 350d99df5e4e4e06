# expect: 1 nope.yaml: cannot read the goal file: No such file or directory
design {tmp}/nope.yaml
