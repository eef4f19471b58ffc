# The protocol of seed 000 (Jebri et al. 2020, section 5.2), the same as `--exercise paper`:
# q_d,i = A_i + B_i sin(omega_i t + phi_i), starting at rest at q = (0, pi/4).
exercise:
  name: paper
  duration: 40
  start_position: [0.0, 0.7853981633974483]
  shoulder: {A: 0.3141592653589793, B: 0.3141592653589793, omega: 0.4, phi: 0.0}
  elbow: {A: 0.7853981633974483, B: 0.3141592653589793, omega: 0.5, phi: -1.5707963267948966}
