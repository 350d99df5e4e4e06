# expect: 2 --seam-ratio sets the seam of --contact: add --contact or drop it
section --ratio 2 --p-star 1 --seam-ratio 0.1
