# expect: 2 Invalid value for '--jobs': 'many'
predict designs/finger.yaml --json --jobs many
