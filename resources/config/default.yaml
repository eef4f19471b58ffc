# ExoRehab: every controller and plant parameter with its default.
# A config file given with --config may hold only some of these keys; the rest keep
# the values below. Units: SI (rad, s, N m, kg, m, A).

controller:
  kind: nn-itsm
  # Sliding surface (13): s = de + alpha int sig(e)^gamma1 + beta int sig(de)^gamma2 + eta
  alpha: [1.0, 1.0]
  beta: [2.0, 2.0]
  gamma1: 0.5555555555555556   # 5/9
  gamma2: 0.7142857142857143   # 5/7
  # Boundary layer of u_SM (62) and the adaptation dead zone: no adaptation while ||s|| < delta.
  delta: 0.2
  K: [1.0, 1.0]
  gamma_theta: 1.0
  hidden: {M: 5, C: 5, G: 5, D: 5}
  # Gamma_{1N}, Gamma_{2N} of the adaptation laws (56), N = M, C, G, D.
  learning_rate: {M1: 2.0, M2: 2.0, C1: 2.0, C2: 2.0, G1: 2.0, G2: 2.0, D1: 2.0, D2: 2.0}
  freeze_below_delta: true
  # The seed-001 controllers (Berghuis, Ortega, Nijmeijer 1993), e = q - q_d; the defaults
  # are the paper's simulation study on the payload arm. Gains for the exoskeleton:
  # berghuis-exo.yaml, berghuis-known-exo.yaml, slotine-li-exo.yaml, pd-exo.yaml.
  # Estimates (initial_estimate, gravity_model): zero, device (the device without its
  # load: no subject / no payload) or plant (the plant as simulated).
  # (30)-(31): tau = Y(q, dq - lambda e, dq_d, ddq_d) theta_hat - Kd de - Kp e,
  # lambda = lambda0 / (1 + ||e||), dtheta_hat = -gamma Y^T s, s = de + lambda e.
  berghuis: {kp: [75.0, 75.0], kd: [40.0, 40.0], lambda0: 0.5, gamma: 15.0, initial_estimate: device}
  # (2)-(3): the same torque with the plant's parameters, nothing adapted.
  berghuis-known: {kp: [75.0, 75.0], kd: [40.0, 40.0], lambda0: 0.5}
  # tau = Y(q, dq, dq_r, ddq_r) theta_hat - Kd s, s = de + lambda0 e.
  slotine-li: {kd: [25.0, 25.0], lambda0: 1.0, gamma: 15.0, initial_estimate: device}
  # tau = G_hat(q) - Kp e - Kd de.
  pd: {kp: [75.0, 75.0], kd: [40.0, 40.0], gravity_model: plant}
  # The passive stretch assessment: u = M_exo (ddq_d - Kp e - Kd de) + the exo's own model.
  assessment-pd: {kp: [1600.0, 1600.0], kd: [80.0, 80.0]}

plant:
  gravity: 9.81
  substeps: 4                  # RK4 sub-steps per 1 ms control period
  shoulder:
    # Exoskeleton upper link (the subject's upper arm is added from Winter's tables;
    # with a subject the link length follows the subject's upper arm).
    link: {mass: 1.6, com: 0.14, inertia_com: 0.015, length: 0.30}
    # Maxon RE40-class motor, 160:1 gear; torque limit = kt * N * efficiency * current_limit.
    actuator: {torque_constant: 0.0302, gear_ratio: 160.0, efficiency: 0.72, current_limit: 12.0, rotor_inertia: 1.34e-5}
    friction: {viscous: 0.3, coulomb: 0.6, smoothing_velocity: 0.01}
    # Relaxed shoulder of the subject (only when a subject wears the exoskeleton).
    passive: {stiffness: 10.8, damping: 0.76, rest_angle: 0.0}
    limits: {position_min: -0.5, position_max: 2.6, velocity_max: 2.0, acceleration_max: 10.0}
    # The mechanical end stops: stiff springs (one-sided, with damping while in contact)
    # 0.2 rad outside the range of motion; the device's limit switches sit 0.06 rad inside
    # them (hal/epos2/emulated_device.h). stiffness 0: no stop.
    stop: {position_min: -0.70, position_max: 2.80, stiffness: 3000.0, damping: 30.0}
  elbow:
    link: {mass: 1.0, com: 0.12, inertia_com: 0.006, length: 0.28}
    actuator: {torque_constant: 0.0302, gear_ratio: 100.0, efficiency: 0.72, current_limit: 12.0, rotor_inertia: 1.34e-5}
    friction: {viscous: 0.2, coulomb: 0.4, smoothing_velocity: 0.01}
    passive: {stiffness: 8.7, damping: 0.61, rest_angle: 0.0}
    limits: {position_min: 0.0, position_max: 2.4, velocity_max: 2.0, acceleration_max: 10.0}
    stop: {position_min: -0.20, position_max: 2.60, stiffness: 3000.0, damping: 30.0}
  sensor:
    encoder_counts_per_motor_rev: 2000.0   # 500 lines, quadrature
    velocity_filter_cutoff_hz: 50.0
    velocity_noise_sigma: 0.0
  disturbance:
    offset: [0.0, 0.0]
    amplitude: [0.0, 0.0]
    frequency_hz: 0.0
    start_time: 0.0

# The passive stretch assessment: each stretch ends where the joint's passive torque (the
# measured torque less the arm's gravity and inertia and the gearbox friction) reaches this,
# N m per joint (shoulder, elbow), or where the drive's torque reaches 0.85 of its limit,
# whichever comes first. Chosen from the drives (limits 41.7 and 26.1 N m): with the arm's
# gravity (up to about 19 N m at a horizontal shoulder for a 95 kg subject, 5 N m at the elbow)
# and the fast stretch's damping and reflex (up to about 4 N m) on top, the drive stays below
# 0.8 of its limit (33 and 17 N m); and within the torques clinicians stretch to by hand.
assessment:
  end_feel_torque: [10.0, 8.0]

# The session runtime (every session: simulate, run, session run, the GUI).
session:
  period: 0.001                 # s, the control period: the one clock of the controllers,
                                # the plant, the drives and the metrics
  wake_spin_us: 0                # paced: sleep until this long before each deadline, then
                                # spin (less wake-up latency on an idle or virtual CPU)
  pause_ramp_time: 1.5          # s to slow to a hold on pause, or back up on resume
  return_speed: 0.3             # rad/s peak speed of the return to rest on stop
  rest_hold_time: 0.5           # s held at rest before the session completes
  # Every session starts where the arm is: a quintic from the measured posture to the
  # exercise's state at t = 0 (no step), inside the range of motion. off: seed 000's step
  # start, for reproducing the paper.
  approach: on
  approach_speed: 0.2           # rad/s peak joint speed of the approach
  approach_min_time: 1.0        # s, the shortest approach
  # The arm is held from the first cycle after enable, whatever the controller and its
  # weights: the device's and the subject's model (Winter's tables) as a computed torque
  # along the posture held (the measured one at enable, then the session's trajectory), with
  # a PID for what the model gets wrong. From the approach on it is blended out, no faster
  # than hold_release_time and only while the session tracks within hold_error_ok (rad);
  # above it the hold takes the arm back. off: the controller alone from enable (a cold
  # NN-ITSM then lets the forearm fall until it has learned).
  hold: on
  hold_kp: [80.0, 50.0]         # N m/rad
  hold_kd: [10.0, 4.0]          # N m s/rad
  hold_ki: [160.0, 100.0]       # N m/(rad s)
  hold_integral_limit: 8.0      # N m
  hold_release_time: 3.0        # s
  hold_error_ok: 0.0087         # rad (0.5 degree)
  realtime_priority: 80         # SCHED_FIFO priority when permitted
  telemetry_capacity: 65536     # samples in the real-time -> consumers ring (65 s)
  event_capacity: 1024

# Checked every control cycle; a trip puts the hardware in the safe state at once.
# The range of motion is the plant's joint limits (or the subject's, from the database).
safety:
  position_margin: 0.1          # rad beyond the range of motion
  velocity_limit: [2.5, 2.5]    # rad/s
  tracking_error_limit: 0.6     # rad
  saturation_cycles_limit: 1000 # consecutive cycles at the torque limit
  # Timing (paced sessions): the control gap is the wall time between two torque commands.
  stall_warning: 0.005          # s: a longer gap is one warning event, with its length
  max_control_gap: 0.025        # s: a longer gap ends the exercise with the smooth stop;
                                # a second one, the safe state. Below the drives' master
                                # heartbeat timeout minus one heartbeat period (drives.yaml)
  max_missed_share: 0.2         # more deadlines missed in any 1 s window: the safe state
  watchdog_timeout: 0.5         # s without a heartbeat from the application (paced sessions)
  window_silence: 1.0           # s the GUI's window may stop responding before the smooth
                                # stop (ended early); the CLI has no window to watch
