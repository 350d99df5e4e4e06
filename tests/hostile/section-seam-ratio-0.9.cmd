# expect: 2 e_seam/W = 0.9 is outside the supported 0 <= e_seam/W <= 0.5
section --ratio 2 --p-star 1 --seam-ratio 0.9 --contact
