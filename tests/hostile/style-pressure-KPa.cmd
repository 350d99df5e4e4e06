# expect: 2 unknown unit 'KPa' for a pressure in '80KPa': did you mean 'kPa'?
predict designs/finger.yaml -p 80KPa
