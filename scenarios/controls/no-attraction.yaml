# The mechanical floor of the quick scenario (docs/engine.md, "The mechanical floor"): the
# same 150 platelets with the double layer and van der Waals switched off, settled in a
# centrifuge. Every DLVO bed is read against this pile: what the colloidal forces add or take
# away in e and C_N.
#
# Why a centrifuge: under 1 g a platelet weighs 4e-4 pN, which a 600 N/m contact holds at an
# overlap of 7e-10 nm; at heights of micrometres double precision resolves positions to
# ~1e-12 nm, so forces are known to ~1e-3 of a weight and SPEC 10's mean ratio (1e-5) cannot
# be met, and the scaled masses (stiffness 1e9 times the weight's) move such a platelet
# ~1e-10 nm per step: the 1 g control freezes at e = 16.4 with platelets touching nothing.
# With linear contacts, Coulomb friction and rolling friction proportional to the normal
# force, g enters only through the overlaps against the thickness (at 1e8 g the deepest,
# a platelet on the floor under the whole column, is 2.9 nm, 7 % of the 40 nm), so the
# rigid-limit pile should not depend on it; 1e8 g rests in ~30,000 steps, 1e7 g in ~140,000.
# docs/engine.md gives e at 1e6, 1e7 and 1e8 g and under halved and doubled artificial
# parameters (tools/sweep/knob_sweep.py): e 5.3 +- 0.4, C_N 4.4 +- 0.1 over 36 runs at rest.
scenario:
  name: quickstart-no-attraction
platelets:
  count: 150
box:
  initial_void_ratio: 21.0
  seed: 1
medium:
  concentration: 0.16 mol/L
interaction:
  dlvo_scale: 0   # no double layer, no van der Waals: contacts, friction and rolling only
  contact:
    normal_stiffness: 600 N/m
integrator:
  near_step_fraction: 1.0
  gravity: 9.81e8 m/s^2   # 1e8 g
sedimentation:
  max_steps: 200000
  record_every: 10000
compression:
  enabled: false
