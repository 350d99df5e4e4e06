# expect: 1 outside the cross-section model; nothing predicted
# command: predict
format: 1
name: hostile-radial-ratio
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
patches: {paper: {material: pla-paper-1500}}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  manifold: {width: "4 mm"}
  stiffening: {patch: paper, faces: {alternate: 2}}
pressures: {values: ["50 kPa"]}
