# expect: 2 a .json name promises JSON, but the solved design is written as .yaml
design designs/goals/lifter.yaml -o {tmp}/o.json
# absent: o.json
