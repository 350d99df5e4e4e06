# expect: 1 nope.csv: cannot read the data file: No such file or directory
measure fit {tmp}/nope.csv --thickness-plus "250 um" --thickness-minus "160 um"
