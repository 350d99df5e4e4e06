# expect: 1 nope.yaml: cannot read the design file: No such file or directory
predict {tmp}/nope.yaml
