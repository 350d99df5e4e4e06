# yaml-language-server: $schema=../../tubenet-design.schema.json
# Goal: a gripper that grabs at 80 kPa. Neighbouring tubes touch at the
# grab pressure (first contact, paper Supp. E), and the curl then stops
# growing; at half that pressure it must already wrap an object of 18 mm
# radius. It curls past a full turn from about 10 kPa and rolls up (its end
# tube pressing on the turn outside it): 18 mm is the rolled shape's mean
# radius (the 14 mm of earlier releases was the chain passing through
# itself). The tube width and the patch (PET 100 or 200 um, measured B+) are free:
#   tubenet design designs/goals/gripper.yaml -o designs/gripper.yaml
format: 1
name: gripper
description: Eight tubes that wrap an 18 mm radius at 40 kPa and grab at 80 kPa.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet:
    material: pet-100
    measured_stiffness: {choose: ["5 mN*m", "10 mN*m"]}   # PET 100 um or 200 um
network:
  length: "300 mm"
  seam_width: "1 mm"
  tubes: {count: 8, width: {between: ["12 mm", "28 mm"]}}
  stiffening: {patch: pet, faces: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  values: ["40 kPa", "80 kPa"]
targets:
  - name: grab
    first_contact: "80 kPa"
    tolerance: "3 %"
  - name: wrap
    pressure: "40 kPa"
    radius: "18 mm"
    tolerance: "10 %"
