# expect: 1 does not alternate curls every spoke the same way
format: 1
name: hostile-radial
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  manifold: {width: "4 mm"}
  stiffening: {patch: pet, faces: verso}
patches: {pet: {material: pet-100}}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
