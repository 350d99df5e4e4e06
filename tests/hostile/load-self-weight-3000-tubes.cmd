# expect: 2 --self-weight: tests/hostile/data/finger-3000.yaml has 3000 tubes; the weighted chain is solved for at most 500
load tests/hostile/data/finger-3000.yaml -p 30kPa --case cantilever -f 0N --self-weight
