# expect: 1 tests/hostile/data/rows-2001.csv:2002: more than 2000 measurements
measure fit tests/hostile/data/rows-2001.csv --thickness-plus "250 um" --thickness-minus "160 um" -o {tmp}/m.yaml
# absent: m.yaml
