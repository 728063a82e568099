# The paper scenario n0.16 (500 platelets, a box 3 platelet diameters wide) with side walls
# and with periodic lateral boundaries (box.lateral), to 1 MPa: the levels above, where the
# penalty contact at 600 N/m lets a platelet sink half its thickness into the top wall, are
# the issue of docs/paper-runs.md and not what this comparison is about. Results in
# docs/engine.md, "Periodic lateral boundaries".
base: ../paper/n0.16.yaml
name: paper-lateral
set:
  compression.levels: {from: 1 kPa, to: 1 MPa, per_decade: 4}
grid:
  box.lateral: [walls, periodic]
summary:
  stresses: [10 kPa, 100 kPa, 1 MPa]
local: {jobs: 1, threads: 1}
