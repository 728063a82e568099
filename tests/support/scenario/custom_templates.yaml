# A scenario with custom platelet templates (issue 12): a fuzzing seed and a loader fixture.
platelets:
  count: 30
  templates:
    - polygon: [[0.4395, 0.1820469], [0.1820469, 0.4395], [-0.1820469, 0.4395],
                [-0.4395, 0.1820469], [-0.4395, -0.1820469], [-0.1820469, -0.4395],
                [0.1820469, -0.4395], [0.4395, -0.1820469]]
      polygon_unit: um
      thickness: 40 nm
      weight: 2
    - {polygon: [[0, 0], [300 nm, 0], [300 nm, 200 nm], [0, 200 nm]], thickness: 20 nm}
box: {initial_void_ratio: 21.0, seed: 3}
