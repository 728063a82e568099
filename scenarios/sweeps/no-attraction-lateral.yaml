# The mechanical floor (scenarios/controls/no-attraction.yaml: the quick bed without the
# colloidal forces, in a centrifuge, at rest as a jammed pile) with side walls and with
# periodic lateral boundaries, three seeds: whether the walls change the pile, in states at
# rest. Results in docs/engine.md, "Periodic lateral boundaries".
base: ../controls/no-attraction.yaml
name: no-attraction-lateral
grid:
  box.lateral: [walls, periodic]
  box.seed: [1, 2, 3]
summary:
  stresses: []
local: {jobs: 1, threads: 1}
