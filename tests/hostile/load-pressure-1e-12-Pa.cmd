# expect: 2 1e-12 Pa gives P* below 1e-06 on some tube
load designs/finger.yaml -p 1e-12Pa -f 1N
