# Slotine-Li adaptive controller on the exoskeleton: the seed-000 protocol on s2, the
# estimate starting from the device alone.
controller:
  kind: slotine-li
  slotine-li: {kd: [30.0, 20.0], lambda0: 4.0, gamma: 10.0, initial_estimate: device}
