# expect: 0 self-weight 1770 g, gravity at -90 deg
load tests/hostile/data/finger-3000.yaml -p 30kPa --case cantilever -f 0N --self-weight
