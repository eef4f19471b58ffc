# Berghuis known-parameter controller (seed 001, (2)-(3)) on the exoskeleton: the
# plant's parameters (device + subject) are known exactly; the seed-000 protocol on s2.
controller:
  kind: berghuis-known
  berghuis-known: {kp: [150.0, 100.0], kd: [30.0, 20.0], lambda0: 1.0}
