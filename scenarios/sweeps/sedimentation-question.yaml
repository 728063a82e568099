# Why is the paper's sediment dense? (issue 11, runs 2): the quick scenario's 150 platelets,
# sedimentation only, two seeds, with the printed physics beside each candidate explanation:
# no colloidal forces (the mechanical floor), the paper's angle ranges, weaker colloidal
# forces (dlvo_scale by decades), a centrifuge, and the printed Eq. 3 for the Debye length.
# docs/sweeps.md; the numbers need states at rest (summary.csv says which are).
#   build/tools/claydem sweep scenarios/sweeps/sedimentation-question.yaml --out out/sed-q
base: ../quickstart.yaml
name: sedimentation-question
set:                      # every run: sedimentation only, with the control's budget
  compression: none
  sedimentation.max_steps: 200000
runs:
  - {name: printed}
  - {name: no-dlvo, interaction.dlvo_scale: 0}
  - {name: paper-angles, interaction.skip_dl_above: 10 deg,
     interaction.skip_vdw_between: [10 deg, 80 deg]}
  - {name: dlvo-1e-3, interaction.dlvo_scale: 1e-3}
  - {name: dlvo-1e-6, interaction.dlvo_scale: 1e-6}
  - {name: dlvo-1e-9, interaction.dlvo_scale: 1e-9}
  - {name: gravity-1e4, integrator.gravity: 9.81e4 m/s^2}
  - {name: gravity-1e8, integrator.gravity: 9.81e8 m/s^2}
  - {name: paper-eq3, medium.debye_convention: paper_eq3}
grid:
  box.seed: [1, 2]
local: {threads: 1}
slurm: {time: "04:00:00", cpus_per_task: 1}
