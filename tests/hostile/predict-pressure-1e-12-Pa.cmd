# expect: 2 1e-12 Pa gives P* below 1e-06 on some tube, where the model cannot start (the network is flat there): use at least 0.006 Pa
predict designs/finger.yaml -p 1e-12Pa
