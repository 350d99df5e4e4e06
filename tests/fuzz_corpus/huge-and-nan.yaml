format: 1
name: x
sheets: {recto: tpu-nylon-160, verso: tpu-nylon-160}
network: {length: "1e400 mm", tubes: {count: 3, width: "nan mm"}}
pressures: {values: ["inf kPa"]}
