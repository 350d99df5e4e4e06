# expect: 1 /missing/x.txt: cannot write the output: No such file or directory
predict designs/finger.yaml -o {tmp}/missing/x.txt
