# The mechanical floor in miniature (issue "Every recorded state at rest", item 4): 40
# platelets without double layer and van der Waals settle in a centrifuge (gravity x 1e8) and
# must reach rest by SPEC 10's criteria as a jammed pile, C_N well above hit-and-stick's ~2.
# Under 1 g a platelet's weight (4e-4 pN) against a 600 N/m contact is an overlap of
# 7e-10 nm, below what double precision resolves at micrometre heights (docs/engine.md,
# "The mechanical floor"); with linear contacts, Coulomb friction and rolling friction
# proportional to the normal force nothing else depends on g while the overlaps stay small
# against the thickness (here at most 0.7 nm, on the floor, against 40 nm).
scenario: {name: no-attraction-small}
platelets: {count: 40}
box: {initial_void_ratio: 12.0, seed: 1, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
interaction: {dlvo_scale: 0, contact: {normal_stiffness: 600 N/m}}
integrator: {near_step_fraction: 1.0, gravity: 9.81e8 m/s^2}
sedimentation: {max_steps: 60000, record_every: 60000}
compression: {enabled: false}
output: {paraview: false}
