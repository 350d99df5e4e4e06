# expect: 1 cannot write the output: Is a directory
predict designs/finger.yaml -o {tmp}
