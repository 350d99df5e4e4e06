# expect: 0 at 90 deg
load designs/finger.yaml -p 30kPa --case cantilever -f 0.1N --direction 90deg
