# expect: 2 10000000 P* values asked; one run solves at most 10000
section --ratio 2 --p-star-range 1:10:10000000
