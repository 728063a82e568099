# Quick start: 150 platelets settle in sea water (0.16 mol/L) and are compressed to 1 MPa.
# Every key not given takes its default (docs/input-reference.md). The step budgets below
# keep the run to a few minutes on 2 cores; a stage that hits its budget says so in the log,
# in the CSVs (converged = 0) and in summary.json.
scenario:
  name: quickstart
platelets:
  count: 150
box:
  initial_void_ratio: 21.0
  seed: 1
medium:
  concentration: 0.16 mol/L
interaction:
  contact:
    # Stiffer than Table 1's K_n = 2 E R = 1.83 N/m, under which an edge-to-face van der
    # Waals bond (~60 nN at d_m) sinks ~30 nm into the face (docs/engine.md, "Contact
    # stiffness").
    normal_stiffness: 600 N/m
integrator:
  near_step_fraction: 1.0   # the in-contact step cap, 1.0 d_m: transmits the load
sedimentation:
  max_steps: 20000
  record_every: 5000
compression:
  control: stress
  levels: {from: 1 kPa, to: 1 MPa, per_decade: 4}
  # A level ends as soon as it is at rest (SPEC 10); this is the safety net. On 2026-12-25
  # (later) the 100 kPa, 316 kPa and 1 MPa levels of seed 1 came to rest within it (one and four
  # of the five levels from 100 kPa to 1 MPa for seeds 2 and 3); the levels from 56 kPa up hold
  # their load but the others still creep by more than 1 pm per step, and below that the gel is
  # still collapsing under its load when the budget ends (docs/engine.md, "Relaxation"). Those
  # levels say so.
  max_steps_per_level: 40000
