# expect: 2 'nan': expected an angle such as 90deg
load designs/finger.yaml -p 30kPa --case cantilever -f 0.1N --direction nan
