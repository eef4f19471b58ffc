# Two maxon EPOS2 drives on CAN (CANopen, CiA 402 current mode). Joint <-> motor units
# must match the mechanics: the defaults are those of the simulated plant
# (resources/config/default.yaml, plant.*.actuator and plant.sensor).
drives:
  heartbeat_producer_ms: 10          # each drive's 0x1017
  heartbeat_consumer_timeout_ms: 30  # the master declares a drive lost after this
  master_node_id: 127                # the master's heartbeat: COB-ID 0x77F
  master_heartbeat_ms: 10            # sent from the real-time cycle
  master_heartbeat_timeout_ms: 50    # each drive's 0x1016: faults (EMCY 0x8130) after this
  missing_tpdo_cycles: 3             # consecutive SYNC cycles without a drive's TPDOs
  tpdo_wait_s: 0.0005                # how long read() waits for the TPDOs after SYNC
  sdo_timeout_s: 0.1
  state_transition_timeout_s: 0.5    # every CiA 402 transition
  log_interface: can0                # interface name written in --can-log files
  shoulder:
    node_id: 1
    gear_ratio: 160
    encoder_counts_per_motor_rev: 2000
    torque_constant: 0.0302          # N m / A
    efficiency: 0.72
    current_limit: 12.0              # A
    max_position_step: 0.05          # rad per period; a larger step is an encoder jump
  elbow:
    node_id: 2
    gear_ratio: 100
    encoder_counts_per_motor_rev: 2000
    torque_constant: 0.0302
    efficiency: 0.72
    current_limit: 12.0
    max_position_step: 0.05
