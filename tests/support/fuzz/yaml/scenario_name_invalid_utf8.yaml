scenario:
  name: !!binarysurface_potential:teral_size: "2.4 \u00b5gap_nm:d: 0x7fffffffffffffff}
integrator8 {time_step: 1e-300 s, gravity: -0 m/s^2}
c’šŒ–on: {control: strain, levels: [], final_ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿstress: none}
