# expect: 0 finger: 30 kPa, cantilever
load designs/finger.yaml -p 30kPa --case cantilever -f 0.1N --self-weight --gravity 1.5708rad
