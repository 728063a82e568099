# Side walls or periodic lateral boundaries (box.lateral), against the box width: the quick
# scenario (150 platelets in a box 3 platelet diameters wide, the automatic lateral size
# 3.377 um) and the same bed 6 and 12 diameters wide (4 and 16 times the platelets, the same
# initial void ratio and so the same height). One load level per decade to keep the widest
# runs to a workstation's afternoon. Results and their status in docs/engine.md, "Periodic
# lateral boundaries".
base: ../quickstart.yaml
name: box-width
set:
  compression.levels: {from: 1 kPa, to: 1 MPa, per_decade: 1}
grid:
  box.lateral: [walls, periodic]
runs:
  - {name: w3}
  - {name: w6, platelets.count: 600, box.lateral_size: 6.754 um}
  - {name: w12, platelets.count: 2400, box.lateral_size: 13.508 um}
summary:
  stresses: [10 kPa, 100 kPa, 1 MPa]
local: {jobs: 1, threads: 2}
