# expect: 1 tests/hostile/data/phi-200-400.csv:2: phi = 200 deg: a junction angle lies between -90 and 90 deg
measure fit tests/hostile/data/phi-200-400.csv --thickness-plus "250 um" --thickness-minus "160 um"
