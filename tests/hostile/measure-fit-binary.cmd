# expect: 1 tests/hostile/data/binary.csv: not a text file (contains NUL bytes): expected a CSV
measure fit tests/hostile/data/binary.csv --thickness-plus "250 um" --thickness-minus "160 um"
