# yaml-language-server: $schema=../tubenet-design.schema.json
# Two different TPU-coated textiles welded together (90 um on 160 um):
# B+/B- = 8, the paper's lowest asymmetry (Supp. B), no patch needed.
format: 1
name: textile-ratio-8
description: Eight 20 mm tubes of 160 um on 90 um textile (B+/B- = 8).
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-90
network:
  length: "220 mm"
  seam_width: "1 mm"
  tubes: {count: 8, width: "20 mm"}
inlet: {connector: luer-3/32, side: right}
pressures:
  sweep: {from: "0.5 kPa", to: "60 kPa", steps: 12, spacing: log}
