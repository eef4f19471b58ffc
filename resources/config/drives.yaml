# Two maxon EPOS2 drives on CAN (CANopen, CiA 402 current mode). Joint <-> motor units
# must match the mechanics: the defaults are those of the simulated plant
# (resources/config/default.yaml, plant.*.actuator and plant.sensor) and of the emulated
# bench (hal/epos2/emulated_device.h). hal/README.md describes the cycle and the sequences.
drives:
  heartbeat_producer_ms: 10          # each drive's 0x1017
  heartbeat_consumer_timeout_ms: 30  # the master declares a drive lost after this
  master_node_id: 127                # the master's heartbeat: COB-ID 0x77F
  master_heartbeat_ms: 10            # sent from the real-time cycle
  master_heartbeat_timeout_ms: 50    # each drive's 0x1016: faults (EMCY 0x8130) after this
  missing_tpdo_cycles: 3             # consecutive SYNC cycles without a drive's TPDOs
  tpdo_wait_s: 0.0005                # how long read() waits for the TPDOs after SYNC
  sync_response_s: 0.00015           # the drive's SYNC-to-TPDO time (measure it: candump -t)
  sdo_timeout_s: 0.1
  state_transition_timeout_s: 0.5    # every CiA 402 transition by SDO (set-up)
  enable_timeout_s: 0.2              # to "operation enabled" in the cycle, at every start
  log_interface: can0                # interface name written in --can-log files
  # The bus: its bitrate, and the cycle's frames checked against it before the bus is
  # opened (the worst case of bit stuffing, at most bus_load_limit of a control period, and
  # the last TPDO inside tpdo_wait_s). compact: TPDO1 = statusword + position + current, two
  # frames a cycle, the velocity derived from the position (velocity_filter_hz); classic:
  # TPDO1 = statusword + position and TPDO2 = velocity + current, four frames, which at
  # 1 Mbit/s do not arrive within 0.5 ms.
  bitrate: 1000000
  pdo_mapping: compact
  bus_load_limit: 0.6
  velocity_filter_hz: 50
  tpdo3_inhibit_100us: 10            # the limit switches' TPDO3, at most every 1 ms
  software_limit_margin: 0.15        # rad beyond position_min/max: the drive's 0x607D
  shoulder:
    node_id: 1
    gear_ratio: 160
    encoder_counts_per_motor_rev: 2000
    torque_constant: 0.0302          # N m / A
    efficiency: 0.72
    current_limit: 12.0              # A: the setpoint's clamp, the drive's 0x6410 sub 2
    continuous_current_limit: 6.0    # A: the motor's thermal rating, 0x6410 sub 1
    max_position_step: 0.05          # rad per period; a larger step is an encoder jump
    # The transmission: q = direction * counts / counts_per_radian + home_angle. direction
    # -1: the motor turns the joint the other way round (checked at commissioning).
    # home_angle: the joint's angle at the drive's home, the index pulse its homing method
    # ends on (measured once per device, with a goniometer, at commissioning).
    direction: 1
    home_angle: -0.624292            # rad
    position_min: -0.5               # rad: the device's range (the posture check)
    position_max: 2.6
    # Homing (the drive's homing mode): negative-limit-switch (1), positive-limit-switch
    # (2), positive-stop (-1), negative-stop (-2) (current threshold against the stop, then
    # the index), index-negative (33), index-positive (34); in the motor's directions.
    homing_method: negative-limit-switch
    homing_switch_speed: 0.25        # rad/s, searching the switch
    homing_zero_speed: 0.05          # rad/s, from the switch to the index
    homing_acceleration: 2.0         # rad/s^2
    homing_current_threshold: 3.0    # A, the stop methods
    homing_timeout_s: 40
    # The holding brake (from its datasheet; at least its real delays): the enable
    # sequence waits the release delay, a normal stop the engage delay.
    brake_release_delay_s: 0.030
    brake_engage_delay_s: 0.020
  elbow:
    node_id: 2
    gear_ratio: 100
    encoder_counts_per_motor_rev: 2000
    torque_constant: 0.0302
    efficiency: 0.72
    current_limit: 12.0
    continuous_current_limit: 6.0
    max_position_step: 0.05
    direction: -1                    # the elbow's motor is mounted the other way round
    home_angle: -0.111726
    position_min: 0.0
    position_max: 2.4
    homing_method: positive-limit-switch   # the motor's positive is the joint's low end
    homing_switch_speed: 0.25
    homing_zero_speed: 0.05
    homing_acceleration: 2.0
    homing_current_threshold: 3.0
    homing_timeout_s: 40
    brake_release_delay_s: 0.030
    brake_engage_delay_s: 0.020
