# expect: 2 'inf': expected an angle such as 90deg, 1.5rad or -90 (degrees)
load designs/finger.yaml -p 30kPa --case cantilever -f 0.1N --self-weight --gravity inf
