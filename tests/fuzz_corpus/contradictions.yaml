format: 1
name: x
sheets: {recto: {thickness: "0 mm"}, verso: {youngs_modulus: "4 GPa"}}
network: {length: "150 mm", tubes: {count: 2000, width: ["1 mm"]}}
pressures: {sweep: {from: "1 kPa", to: "0.5 kPa", steps: 3}}
