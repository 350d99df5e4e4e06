# expect: 1 tests/hostile/pressure-1e-12-Pa.yaml:25:3: pressures: 1e-12 Pa gives P* below 1e-06
predict tests/hostile/pressure-1e-12-Pa.yaml
