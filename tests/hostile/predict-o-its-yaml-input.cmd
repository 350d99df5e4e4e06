# expect: 2 a .yaml name promises YAML, but the output is a .json, a .csv or a .txt file
predict {tmp}/x.yaml -o {tmp}/x.yaml
# copy: designs/finger.yaml x.yaml
# unchanged: x.yaml
