# expect: 1 tests/hostile/data/latin1.csv: not UTF-8 text (byte
measure fit tests/hostile/data/latin1.csv --thickness-plus "250 um" --thickness-minus "160 um"
