scenario:
  name: !!binary aGVsbG8=
box: {lateral_size: "2.4 \u00b5m", seed: 0x7fffffffffffffff}
integrator: {time_step: 1e-300 s, gravity: -0 m/s^2}
compression: {control: strain, levels: [], final_stress: none}
