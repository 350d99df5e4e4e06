format: 1
name: x
sheets: {recto: tpu-nylon-160, verso: tpu-nylon-160}
patches: {p: {material: pet-100, measured_stiffness: "0.001 mN*m"}}
network: {length: "150 mm", zones: [{name: a, tubes: {count: 2, repeat: ["15 mm"]}, stiffening: {patch: p, faces: {alternate: 0}}}, {name: a, tubes: {width: []}}]}
pressures: {values: []}
