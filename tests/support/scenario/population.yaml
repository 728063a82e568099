# A scenario whose templates are drawn from a size distribution (issue 13): a loader fixture
# and a fuzzing seed. The population's seed is box.seed's (not given).
platelets:
  count: 40
  population:
    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.5, min: 0.3 um, max: 2 um}
    aspect_ratio: [1.0, 1.4]
    thickness: {reference_thickness: 40 nm, reference_diameter: 0.9 um, exponent: 1}
    shape: random_convex
    vertices: [5, 10]
    templates: 24
box: {initial_void_ratio: 21.0, seed: 9}
