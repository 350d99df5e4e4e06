# yaml-language-server: $schema=../tubenet-design.schema.json
# The period-3 alternating lifter (paper Fig. 5a): PET patches on the recto
# of three tubes, then on the verso of the next three, and so on. The
# surface undulates and the part shrinks along its length:
# L/L0 = (W_eff / (n W)) cos(phi) sin(n phi) / sin(phi), n = 3 (as printed;
# tubenet's chain of chords drops the cos(phi) factor, see the README).
# Stroke after contact (Supp. G): L/L0 falls to 0.159 at 800 kPa, just past
# first contact (745 kPa), and rises again to 0.176 at 1 MPa in the rod model
# with contact: no more stroke beyond contact (and seams of these sheets are
# not expected to hold such pressures: see the seam-pressure warning).
format: 1
name: alternating-lifter
description: Twelve 12 mm tubes, PET 100 um patches alternating every 3 tubes.
sheets:
  recto: tpu-nylon-160
  verso: tpu-nylon-160
patches:
  pet100:
    material: pet-100
    measured_stiffness: "10 mN*m"     # B+/B- = 25 on tpu-nylon-160 (paper Supp. B)
network:
  length: "160 mm"
  seam_width: "1 mm"
  tubes: {count: 12, width: "12 mm"}
  stiffening:
    patch: pet100
    faces: {alternate: 3, start: recto}
inlet: {connector: luer-3/32, side: right}
pressures:
  sweep: {from: "5 kPa", to: "150 kPa", steps: 8, spacing: log}
