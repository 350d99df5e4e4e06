# expect: 2 r = 1e6 is outside the supported 1 <= r <= 100000
section --ratio 1e6 --p-star 1 --contact
