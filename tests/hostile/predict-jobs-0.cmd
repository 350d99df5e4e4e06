# expect: 2 Invalid value for '--jobs': 0 is not in the range x>=1
predict designs/finger.yaml --json --jobs 0
