# expect: 2 0.01 x flat length = 1.44 mm is below the span at F = 0 (124.8 mm): use a fraction above 0.8666
load designs/alternating-lifter.yaml -p 50kPa -f 1N --stroke-fraction 0.01 -o {tmp}/l.json
# absent: l.json
