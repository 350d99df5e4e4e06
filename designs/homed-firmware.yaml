# yaml-language-server: $schema=../tubenet-design.schema.json
# Six 15 mm tubes sealed on a machine with endstops (zero: homed) whose
# iron heater is driven by the Duet (temperature_control: firmware).
format: 1
name: homed-firmware
description: >-
  Six tubes of the paper's geometry on a homing machine: the job homes,
  switches the iron heater off, asks for the cold tip on the zero mark,
  sets the work zero there, checks the machine's travel, then (after the
  cold-iron prompt) gives the temperature, checks it, heats and seals.
sheets:
  recto: tpu-nylon-250
  verso: tpu-nylon-160
network:
  length: "150 mm"
  tubes: {count: 6, width: "15 mm"}
inlet: {connector: luer-3/32, side: right}
pressures:
  values: ["10 kPa", "40 kPa"]
rig:
  zero: homed                 # G28, jog the cold tip to the zero mark, G10 L20 (no origin)
  temperature_control: firmware
  tool: 0
  temperature: "450 C"
  heater_limit: "500 C"       # config.g raises the heater limit: M143 H1 S500
  seam_speed: "300 mm/min"
  weight: "300 g"
  travel_height: "5 mm"
  park_height: "40 mm"        # prompts and the end wait here, well above the sheets
