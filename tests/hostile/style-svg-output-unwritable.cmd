# expect: 1 /missing/x.svg: cannot write the SVG: No such file or directory
svg designs/finger.yaml -o {tmp}/missing/x.svg
