# expect: 2 unknown unit 'kpa' for a pressure in '80kpa': did you mean 'kPa'?
predict designs/finger.yaml -p 80kpa
