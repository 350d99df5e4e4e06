# expect: 2 a .yaml name promises YAML, but the output is written as .json, .csv or .txt
predict {tmp}/x.yaml -o {tmp}/x.yaml
# copy: designs/finger.yaml x.yaml
# unchanged: x.yaml
