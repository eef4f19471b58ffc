# PD + gravity baseline on the exoskeleton: the gravity and passive-spring torque of the
# device + subject model compensated, the seed-000 protocol on s2.
controller:
  kind: pd
  pd: {kp: [150.0, 100.0], kd: [30.0, 20.0], gravity_model: plant}
