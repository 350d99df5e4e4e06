# expect: 2 '1e308': use an angle between -360 and 360 deg
load designs/finger.yaml -p 30kPa --case cantilever -f 0.1N --direction 1e308
