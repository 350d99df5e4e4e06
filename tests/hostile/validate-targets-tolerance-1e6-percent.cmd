# expect: 0 a tolerance of 1e6 % is as large as the wanted value itself
validate --targets tests/hostile/tolerance-1e6-percent.yaml
