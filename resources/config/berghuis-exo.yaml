# Berghuis-Ortega-Nijmeijer adaptive controller (seed 001, (30)-(31)) on the exoskeleton:
# the seed-000 protocol on subject s2, RMS error after 10 s about 0.004 rad
# (tests/core/test_seed001_protocol.cpp). The estimate starts from the device alone and
# learns the subject. Check the gains: exorehab-cli check-gains --plant exo --subject s2
#   --lambda0 1 --kp 100 --kd 20 (the smaller of each pair).
controller:
  kind: berghuis
  berghuis: {kp: [150.0, 100.0], kd: [30.0, 20.0], lambda0: 1.0, gamma: 20.0, initial_estimate: device}
