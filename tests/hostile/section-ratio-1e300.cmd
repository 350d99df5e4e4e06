# expect: 2 r = 1e300 is outside the supported 1 <= r <= 100000
section --ratio 1e300 --p-star 1
