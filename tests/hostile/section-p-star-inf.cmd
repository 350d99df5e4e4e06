# expect: 2 P* = inf is outside the supported 1e-06 <= P* <= 10000
section --ratio 2 --p-star inf
