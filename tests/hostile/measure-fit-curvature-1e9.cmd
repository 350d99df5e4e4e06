# expect: 1 tests/hostile/data/curvature-1e9.csv:2: curvature 1e+09 1/m is beyond the model's largest for this width
measure fit tests/hostile/data/curvature-1e9.csv --thickness-plus "250 um" --thickness-minus "160 um"
