# expect: 1 tests/hostile: cannot read the design file: Is a directory
load tests/hostile -p 50kPa -f 1N
