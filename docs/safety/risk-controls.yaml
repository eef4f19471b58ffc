# Risk controls in the software (ISO 14971 7.1, IEC 62304 5.2.3 and 7.2): each names the
# hazards it answers (hazards.yaml), the requirements it realises (requirements.yaml) and
# where it lives in the code. `kind` is ISO 14971's order of preference: `by design`
# (inherently safe design), `protective measure` (in the device or the software), or
# `information for safety` (what the user is told).
#
# The tests that verify a control carry its id in a one-line tag right above them,
#     // verifies: RC-1            (GoogleTest or a Qt Test function)
#     # verifies: RC-1             (a case of a tests/ script)
# and are listed with their result in build/safety/traceability.md. An `implemented`
# control must have a tagged test that passed in the run the check reads; a `planned` one
# names the issue that implements it and needs no test until that issue sets it
# `implemented`. Ids are allocated here on main: later work takes the next free number.

controls:
  # --- Motion limits, every control cycle -------------------------------------------------
  - id: RC-1
    title: Range of motion checked every cycle
    kind: protective measure
    description: >-
      Before the torque is written, each joint's measured angle is checked against the
      subject's allowed range of motion plus `safety.position_margin` (0.1 rad); outside it
      the session trips to the safe state in the same cycle, naming the joint and the limit.
    hazards: [HAZ-9, HAZ-10, HAZ-2, HAZ-16]
    requirements: [REQ-1]
    where: [core/runtime/safety_supervisor.cpp, core/runtime/session_loop.cpp]
    status: implemented

  - id: RC-2
    title: Velocity limit every cycle
    kind: protective measure
    description: >-
      A joint faster than `safety.velocity_limit` (2.5 rad/s) trips the safe state in the
      same cycle.
    hazards: [HAZ-2, HAZ-20, HAZ-1]
    requirements: [REQ-2]
    where: [core/runtime/safety_supervisor.cpp]
    status: implemented

  - id: RC-3
    title: Tracking error limit every cycle
    kind: protective measure
    description: >-
      |q_d - q| over `safety.tracking_error_limit` (0.6 rad) on any joint trips the safe
      state in the same cycle: the arm is not where the exercise wants it (a runaway, a
      spasm, a blocked or misaligned joint, a wrong direction).
    hazards: [HAZ-2, HAZ-12, HAZ-11, HAZ-1]
    requirements: [REQ-3]
    where: [core/runtime/safety_supervisor.cpp]
    status: implemented

  - id: RC-4
    title: Persistent torque saturation trips
    kind: protective measure
    description: >-
      A torque command at the actuator limit for more than `safety.saturation_cycles_limit`
      consecutive cycles (1000, 1 s) trips the safe state: the device is forcing against
      something (a stiff or spastic joint, an end stop). Single saturated cycles are counted.
    hazards: [HAZ-12, HAZ-2, HAZ-10, HAZ-11]
    requirements: [REQ-3]
    where: [core/runtime/safety_supervisor.cpp]
    status: implemented

  - id: RC-5
    title: Non-finite values never reach the drives
    kind: protective measure
    description: >-
      A non-finite joint angle, velocity, desired angle or controller torque trips the safe
      state (naming which); the CAN backend refuses a non-finite torque into the safe state
      and the simulator never applies one; a learned weight set with a non-finite value is
      never saved.
    hazards: [HAZ-2, HAZ-14]
    requirements: [REQ-4]
    where:
      - core/runtime/safety_supervisor.cpp
      - hal/can_exo.cpp
      - core/sim/simulator.cpp
      - db/weights_repository.cpp
    status: implemented

  - id: RC-6
    title: Torque commands clamped to the actuator's current limit
    kind: protective measure
    description: >-
      The CAN backend converts the joint torque to the drive's current setpoint and clamps
      it to the drive's `current_limit`; the simulator applies no more than the actuator's
      limit. A controller cannot command more than the drives were configured for.
    hazards: [HAZ-2, HAZ-12]
    requirements: [REQ-3]
    where: [hal/can_exo.cpp, core/sim/simulator.cpp, hal/epos2/drive_config.cpp]
    status: implemented

  # --- Stops ------------------------------------------------------------------------------
  - id: RC-7
    title: The safe state at once, and kept
    kind: protective measure
    description: >-
      On a trip or a fault the hardware enters the safe state in the same cycle: zero torque
      from then on, the drives disabled (CiA 402 shutdown), the first fault kept with its
      reason until the next set-up; on CAN the drives leave "operation enabled" within 3
      control periods of the fault.
    hazards: [HAZ-2, HAZ-5, HAZ-19]
    requirements: [REQ-5]
    where: [core/runtime/session_loop.cpp, hal/can_exo.cpp, hal/simulated_exo.cpp]
    status: implemented

  - id: RC-8
    title: The emergency stop from every session state
    kind: protective measure
    description: >-
      An emergency stop (the GUI's button or keys, the CLI's command, `--inject estop@S`)
      goes straight to the safe state from every state: preparing, approaching, running,
      pausing, paused, stopping; also before the first cycle.
    hazards: [HAZ-19, HAZ-2, HAZ-12, HAZ-18]
    requirements: [REQ-6]
    where:
      - core/runtime/session_loop.cpp
      - core/runtime/command_mailbox.h
      - services/session/session_service.cpp
    status: implemented

  - id: RC-9
    title: The emergency stop on every page and on the lock screen
    kind: protective measure
    description: >-
      While a session runs the red EMERGENCY STOP is on the Session page, Escape and F12 are
      the window's keys (so they stop the session from every page), a banner over the other
      pages carries the stop, and the lock screen shows its own emergency stop; the session
      goes on under the lock screen so that it can be stopped there.
    hazards: [HAZ-18, HAZ-19, HAZ-12]
    requirements: [REQ-6]
    where:
      - ui/app/session/estop_button.cpp
      - ui/app/session/session_banner.cpp
      - ui/app/accounts/lock_screen.cpp
      - ui/app/window/main_window.cpp
    status: implemented

  - id: RC-10
    title: A smooth stop, a return to rest, a pause that holds
    kind: by design
    description: >-
      The therapist's Stop, the end of the exercise and a timing fault slow the motion to a
      hold and return the arm to rest along a quintic (no step); Pause slows to a hold and
      Resume speeds back up without a jump; the same during the approach.
    hazards: [HAZ-20, HAZ-18]
    requirements: [REQ-12, REQ-2]
    where: [core/runtime/session_trajectory.cpp, core/exercise/quintic_move.cpp]
    status: implemented

  - id: RC-11
    title: Closing the window during a session asks, then stops smoothly
    kind: protective measure
    description: >-
      Closing the main window while a session runs asks first; confirmed, it stops the
      session smoothly and closes only after the return to rest.
    hazards: [HAZ-18]
    requirements: [REQ-12]
    where: [ui/app/window/main_window.cpp, ui/app/session/session_page.cpp]
    status: implemented

  # --- Timing -----------------------------------------------------------------------------
  - id: RC-12
    title: Timing faults judged in time
    kind: protective measure
    description: >-
      The control gap (wall time between two torque commands) is measured: over
      `stall_warning` (5 ms) one warning event with its length; over `max_control_gap`
      (25 ms) the exercise ends with the smooth stop (`ended_early`); a second such gap, or
      more than `max_missed_share` (0.2) of any 1 s window's deadlines missed, is the safe
      state at once.
    hazards: [HAZ-4]
    requirements: [REQ-7]
    where: [core/runtime/control_timing.cpp, core/runtime/session_loop.cpp]
    status: implemented

  - id: RC-13
    title: The application's gap limit below the drives' heartbeat timeout
    kind: by design
    description: >-
      A configuration whose `max_control_gap` is not below the drives'
      `master_heartbeat_timeout_ms` minus one `master_heartbeat_ms` is refused naming both,
      so the application stops an exercise before the drives stop by themselves.
    hazards: [HAZ-4, HAZ-21]
    requirements: [REQ-7, REQ-18]
    where: [services/session/session_backend.cpp]
    status: implemented

  - id: RC-14
    title: The command watchdog
    kind: protective measure
    description: >-
      In paced sessions the non-real-time side beats the loop; no beat for
      `safety.watchdog_timeout` (0.5 s, on the monotonic clock) trips the safe state.
    hazards: [HAZ-6, HAZ-8]
    requirements: [REQ-7]
    where: [core/runtime/safety_supervisor.cpp, core/runtime/command_mailbox.h]
    status: implemented

  - id: RC-15
    title: No allocation, lock or I/O on the real-time path
    kind: by design
    description: >-
      The control cycle (controllers, supervisor, session loop, CAN backend, SocketCAN send
      and receive) allocates nothing once started; it talks to the other threads through
      wait-free rings and a mailbox, never a lock or a log call.
    hazards: [HAZ-4]
    requirements: [REQ-7]
    where: [core/runtime/spsc_ring.h, core/runtime/session_loop.cpp, hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-16
    title: A real CAN interface is only ever driven paced
    kind: by design
    description: >-
      `simulate` and `run` on `can:IFACE` without `--realtime` are refused before the bus is
      opened, naming the command to use: real drives get the 1 kHz paced, supervised loop
      with its watchdog.
    hazards: [HAZ-4, HAZ-21]
    requirements: [REQ-7]
    where: [services/session/session_backend.cpp]
    status: implemented

  # --- The drives and the bus -------------------------------------------------------------
  - id: RC-17
    title: The drives' heartbeats watched
    kind: protective measure
    description: >-
      Each drive's heartbeat is consumed on the bus clock; a drive silent for
      `heartbeat_consumer_timeout_ms` is lost: the safe state, naming it, also when the loop
      comes back from a stall.
    hazards: [HAZ-5]
    requirements: [REQ-8]
    where: [hal/canopen/heartbeat_monitor.h, hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-18
    title: Missing feedback trips
    kind: protective measure
    description: >-
      A drive whose TPDOs are missing for `missing_tpdo_cycles` (3) consecutive SYNC cycles,
      timed on the monotonic clock, trips the safe state; fewer missing cycles are tolerated
      and counted.
    hazards: [HAZ-5]
    requirements: [REQ-8]
    where: [hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-19
    title: Drive faults, EMCY, bus-off and encoder jumps trip
    kind: protective measure
    description: >-
      EMCY frames are decoded (over-current, following error, heartbeat of the master lost);
      a drive in the CiA 402 Fault state, the controller bus-off or the interface down, a
      transport error, an NMT state change, or a position step larger than
      `max_position_step` (an encoder jump) trip the safe state within 3 periods with the
      reason; malformed or foreign frames are counted and ignored; an error-reset EMCY is
      no fault.
    hazards: [HAZ-5, HAZ-2]
    requirements: [REQ-8]
    where: [hal/can_exo_cycle.cpp, hal/canopen/emcy.cpp, hal/can/socket_can_bus.cpp]
    status: implemented

  - id: RC-20
    title: The CiA 402 state machine driven by the statusword
    kind: by design
    description: >-
      Each drive's state is decoded from its statusword, never assumed from the command
      sent; every transition has a timeout; a missing drive fails the set-up naming it; a
      drive fault is reset only by the next set-up.
    hazards: [HAZ-5, HAZ-19]
    requirements: [REQ-8]
    where: [hal/cia402/cia402_driver.cpp, hal/cia402/cia402_state.cpp, hal/can_exo.cpp]
    status: implemented

  - id: RC-21
    title: The drives watch the master
    kind: protective measure
    description: >-
      From the first cycle the real-time loop sends its own heartbeat (node 127, every
      10 ms); at set-up each drive is told by SDO to consume it (0x1016, 50 ms) and the
      value is read back (a drive that does not keep it is refused). A killed, hung or
      stalled application leaves the drives to stop on their own (quick stop, Fault, current
      off, EMCY 0x8130); a master that comes back finds them faulted and aborts with the
      reason; a new master is watched from its own first heartbeat.
    hazards: [HAZ-6, HAZ-4, HAZ-8]
    requirements: [REQ-9]
    where: [hal/can_exo.cpp, hal/epos2/epos2_setup.cpp, hal/epos2/drive_config.cpp]
    status: implemented

  - id: RC-22
    title: One master per bus on this machine (interface lock)
    kind: protective measure
    description: >-
      `can:IFACE` first takes an exclusive flock on exorehab-can-IFACE.lock, held while the
      backend lives and released by the kernel with its holder; a second session is refused
      before it opens the bus, naming the holder's pid and start time.
    hazards: [HAZ-7]
    requirements: [REQ-10]
    where: [hal/can/interface_lock.cpp]
    status: implemented

  - id: RC-64
    title: One subject and one device in one session across a clinic's stations
    kind: protective measure
    description: >-
      On a clinic server a session takes advisory locks on its subject and on each of its
      commissioned drives (by serial number) before anything is opened or enabled, held by
      its connection until it ends and released by the server when a station dies (TCP
      keepalives, tcp_user_timeout 30 s). A second station is refused before it starts,
      told where the subject or drive is in use ("subject P-014 is in a session on station
      'room-2' since 10:31"); a running session whose lock is gone is marked interrupted by
      the next station that opens the database.
    hazards: [HAZ-7]
    requirements: [REQ-10]
    where: [db/session_locks.cpp, services/session/session_service.cpp, db/session_repository.cpp]
    status: implemented

  - id: RC-23
    title: One master per bus on the wire (listen first)
    kind: protective measure
    description: >-
      Before its set-up sends anything the master listens for two of its heartbeat periods
      and refuses at the first sign of another master: SYNC, a master heartbeat, RPDOs, SDO
      requests or NMT commands for its drives.
    hazards: [HAZ-7]
    requirements: [REQ-10]
    where: [hal/canopen/other_master.cpp]
    status: implemented

  # --- Starting and the exercise ----------------------------------------------------------
  - id: RC-24
    title: Exercises checked against the range and the speed limits
    kind: protective measure
    description: >-
      An exercise is refused, with every fault named (joint, limit, value), when its motion
      leaves the device's or the subject's range of motion, or exceeds the velocity or
      acceleration limits, or its ramp-in is too short for them; the CLI's and the GUI's
      ranges narrow the device's and reach the supervisor's limits.
    hazards: [HAZ-9, HAZ-20, HAZ-18]
    requirements: [REQ-1, REQ-2]
    where: [core/exercise/exercise.cpp, services/session/run_request.cpp, ui/app/exercises/exercise_check.cpp]
    status: implemented

  - id: RC-25
    title: The approach from where the arm is, checked before the drives are enabled
    kind: by design
    description: >-
      Every session starts with a quintic from the measured posture to the exercise's state
      at t = 0 (no step in position, velocity or acceleration), no faster than
      `session.approach_speed`; its whole path is checked against the range of motion before
      the drives are enabled, and a path that would leave it is refused naming the joint.
    hazards: [HAZ-20, HAZ-9]
    requirements: [REQ-11, REQ-1]
    where:
      - core/runtime/approach.cpp
      - core/runtime/session_loop_start.cpp
      - core/exercise/quintic_move.cpp
    status: implemented

  - id: RC-26
    title: The step start refused away from the start posture
    kind: protective measure
    description: >-
      With the approach off (the paper's protocol) a session is refused when the arm is more
      than 0.15 rad from the exercise's start.
    hazards: [HAZ-20]
    requirements: [REQ-11]
    where: [core/runtime/session_loop_start.cpp]
    status: implemented

  - id: RC-27
    title: The exercise's ramp-in
    kind: by design
    description: >-
      Over `ramp_in` seconds the amplitude grows from 0 with a quintic smootherstep, so the
      desired velocity and acceleration stay continuous and within the envelope.
    hazards: [HAZ-20]
    requirements: [REQ-2]
    where: [core/exercise/exercise.cpp, core/exercise/smootherstep.h]
    status: implemented

  # --- Learned weights --------------------------------------------------------------------
  - id: RC-28
    title: Weights blobs checked before use
    kind: protective measure
    description: >-
      Learned weights are a versioned blob with a header (controller kind, joints, hidden
      sizes, format) and a checksum; a blob of another controller, plant or size, or a
      damaged one, is refused with the reason, never read blindly.
    hazards: [HAZ-14]
    requirements: [REQ-13]
    where: [core/control/learned_state_blob.cpp, db/weights_repository.cpp]
    status: implemented

  - id: RC-29
    title: Only this subject's weights, from a completed session unless chosen
    kind: protective measure
    description: >-
      Weights are stored per subject; a warm start offers only the newest set of a completed
      session that fits the controller, names it, and an aborted, ended-early or rescued
      session's set is used only when chosen on purpose (marked as unfinished in the GUI).
    hazards: [HAZ-14]
    requirements: [REQ-13]
    where: [db/weights_choice.cpp, db/weights_repository.cpp, ui/app/subjects/weights_history_model.cpp]
    status: implemented

  # --- Records ----------------------------------------------------------------------------
  - id: RC-30
    title: Only our database, at a version we know
    kind: protective measure
    description: >-
      The database is ours (application_id "EXOR") at a schema version we know; a newer,
      foreign or non-SQLite file is refused and left untouched; migrations keep every
      earlier version's data; WAL, foreign keys and synchronous=FULL.
    hazards: [HAZ-15]
    requirements: [REQ-14]
    where: [db/database.cpp, db/migrations.cpp]
    status: implemented

  - id: RC-31
    title: A crash leaves an interrupted session with its log
    kind: protective measure
    description: >-
      The log is committed in chunks of about 1 s; a session whose process died is marked
      interrupted (with its audit row) when the database is next opened, its log kept.
    hazards: [HAZ-15]
    requirements: [REQ-14]
    where: [db/session_recorder.cpp, db/session_repository.cpp]
    status: implemented

  - id: RC-32
    title: A removed database stops the session and rescues its record
    kind: protective measure
    description: >-
      After every commit the recorder checks that the file at the database's path is still
      the one it writes to; if not, the session stops smoothly with the reason and the
      whole session goes to a rescue file beside the database (mode 0600), which
      `db import-rescue` brings back; a file that is not a rescue file is refused. A full
      disk stops the recording with its reason and keeps what was committed.
    hazards: [HAZ-15]
    requirements: [REQ-14]
    where: [db/session_recorder.cpp, db/rescue_file.cpp, db/rescue_import.cpp]
    status: implemented

  - id: RC-65
    title: A lost clinic server neither stops the session nor loses its record
    kind: protective measure
    description: >-
      On a clinic server a commit that fails because the server's connection is lost does not
      stop the session: that chunk and everything after it (log, events, end, learned
      weights) go into a rescue file in the station's data folder (mode 0600). Every 2 s the
      recorder tries the server again and, once it is back, takes the session's locks again
      or records which station holds one. At the end, and before the station's next session,
      the rescue is imported into the same row: the server's chunks are kept, a chunk whose
      commit reached the server before the connection broke is skipped, the therapist's
      commands and the end get their audit rows. The session's summary and the status bar say
      so in plain words.
    hazards: [HAZ-15]
    requirements: [REQ-14]
    where: [db/session_recorder.cpp, db/rescue_import.cpp, services/records/pending_rescues.cpp,
      services/impedance/session_impedance.cpp]
    status: implemented

  - id: RC-33
    title: The log's chunks read back exactly or are refused
    kind: protective measure
    description: >-
      Every chunk layout reads back bit for bit; a chunk carries zstd's checksum and a
      documented header; a foreign, truncated, newer or damaged chunk is refused naming its
      session and chunk; `db compact` compares each rewritten chunk before storing it.
    hazards: [HAZ-15, HAZ-17]
    requirements: [REQ-14]
    where:
      - db/telemetry_chunk_codec.cpp
      - db/telemetry_chunk_v3.cpp
      - db/telemetry_compaction.cpp
      - db/telemetry_log.cpp
    status: implemented

  - id: RC-34
    title: The tamper-evident audit trail
    kind: protective measure
    description: >-
      Every action (logins, edits, sessions and their commands, exports, account changes) is
      a row with its user; each row carries SHA-256 over its content and the previous row's
      hash; triggers refuse UPDATE, DELETE and a row that does not follow the head (kept in
      the same file); `audit verify` names the first row that does not match, or the
      removed last rows. The chain is unkeyed, so each PDF report prints the head of its
      time and `audit verify --against FILE` checks such witnessed heads: a chain rewritten
      with its hashes recomputed no longer holds them. On a clinic server the head is read
      under a transaction-scoped advisory lock (two stations never chain after one head),
      rows are timed by the server's clock and name their station (hash format 2; format-1
      rows still verify), and the stations' role may append rows but not UPDATE, DELETE or
      TRUNCATE them nor move the head (a SECURITY DEFINER trigger does).
    hazards: [HAZ-16, HAZ-15]
    requirements: [REQ-15]
    where: [db/audit_log.cpp, db/migration_accounts.cpp, db/session_audit.cpp,
            db/audit_witness.cpp, db/migration_stations.cpp, db/pg_station_role.cpp]
    status: implemented

  # --- Who acts ---------------------------------------------------------------------------
  - id: RC-35
    title: Logins with strong passwords and a lock-out
    kind: protective measure
    description: >-
      Passwords of at least 10 characters and not the user name, stored as Argon2id with
      their own salt; five failures in a row lock the account for 5 minutes (recorded); an
      unknown user name costs as much as a wrong password; a password is never an argument
      and never in a log.
    hazards: [HAZ-16]
    requirements: [REQ-16]
    where:
      - services/accounts/password_policy.cpp
      - services/accounts/password_hash.cpp
      - services/accounts/account_service.cpp
    status: implemented

  - id: RC-36
    title: Roles gate the actions
    kind: protective measure
    description: >-
      Therapists run sessions and edit subjects and exercises; only administrators manage
      accounts, archive subjects and read the audit trail; a refusal names the role needed,
      and the GUI shows such actions disabled with the reason.
    hazards: [HAZ-16]
    requirements: [REQ-16]
    where: [services/accounts/role.cpp, ui/app/accounts/role_gate.cpp]
    status: implemented

  - id: RC-37
    title: The idle lock screen
    kind: protective measure
    description: >-
      After `security/idle_lock_minutes` without input the window locks; a running session
      goes on under the lock screen with its emergency stop; during a session only the user
      who runs it or an administrator unlocks.
    hazards: [HAZ-16, HAZ-18]
    requirements: [REQ-16]
    where: [ui/app/accounts/idle_watcher.cpp, ui/app/accounts/lock_screen.cpp]
    status: implemented

  - id: RC-38
    title: The data files private to their user
    kind: protective measure
    description: >-
      The database and rescue files are created 0600 and their folders 0700; a world
      readable file of ours is narrowed to 0600.
    hazards: [HAZ-16]
    requirements: [REQ-16]
    where: [db/database.cpp, core/io/app_paths.cpp]
    status: implemented

  # --- Configuration ----------------------------------------------------------------------
  - id: RC-39
    title: Every configuration value checked
    kind: protective measure
    description: >-
      Config, exercise, subject and drive files: an unknown key, a wrong type or an invalid
      value is an error naming the file, the line and the key; the session records the
      config it ran with (its path and text), also when the file is gone.
    hazards: [HAZ-21]
    requirements: [REQ-18]
    where:
      - core/config/yaml_fields.cpp
      - core/config/session_config.cpp
      - core/config/run_config.cpp
      - hal/epos2/drive_config.cpp
      - services/session/config_file.cpp
    status: implemented

  - id: RC-40
    title: Subjects' data checked
    kind: protective measure
    description: >-
      A subject's body mass and height must be plausible (they size the gravity model and
      the exercise's limits), codes are unique, and an archived subject gets no new session.
    hazards: [HAZ-18, HAZ-21]
    requirements: [REQ-18]
    where: [core/model/body_segments.cpp, db/subject_repository.cpp, services/session/session_recording.cpp]
    status: implemented

  # --- What the user reads ----------------------------------------------------------------
  - id: RC-41
    title: Reports mark what did not complete and what was recomputed
    kind: information for safety
    description: >-
      An aborted or interrupted session's report carries a red notice; figures recomputed
      from what was recorded are marked; the progress report marks sessions that did not
      complete; reports and exports are written whole or not at all; the CSV reads back to
      the recorded samples.
    hazards: [HAZ-17]
    requirements: [REQ-17]
    where:
      - ui/report/session_report.cpp
      - ui/report/progress_report.cpp
      - services/session/session_export.cpp
    status: implemented

  - id: RC-42
    title: No figure without the data for it
    kind: information for safety
    description: >-
      A joint impedance not fitted (too short, too slow, too small a range) says why with
      its figures instead of a number; an ordinary session that did not complete is not
      fitted; the trend shows no minimal detectable change before a day with two
      assessments.
    hazards: [HAZ-17]
    requirements: [REQ-17]
    where:
      - services/impedance/impedance_estimate.cpp
      - services/impedance/not_fitted_text.cpp
      - services/report/impedance_trend.cpp
    status: implemented

  - id: RC-43
    title: Plain words for refusals, faults and ends
    kind: information for safety
    description: >-
      Every refusal, fault, event and end reason reaches the therapist in plain words in the
      interface's language (English, French), each faulty field with its own message next
      to it, never the code's name.
    hazards: [HAZ-18]
    requirements: [REQ-19]
    where:
      - ui/report/event_text.cpp
      - ui/app/accounts/account_text.cpp
      - ui/app/subjects/subject_field_check.cpp
      - ui/app/exercises/exercise_check.cpp
    status: implemented

  - id: RC-44
    title: The header names the subject and the exercise
    kind: information for safety
    description: >-
      The main window's header names the selected subject's code and the exercise, so the
      therapist checks them against the patient before Start.
    hazards: [HAZ-18]
    requirements: [REQ-19]
    where: [ui/app/window/main_window.cpp]
    status: implemented

  # --- Planned: issue 26, the real device -------------------------------------------------
  - id: RC-45
    title: Homing before torque
    kind: protective measure
    description: >-
      A session on `can:` or `can-emulated` is refused, naming the joint, when a drive has
      not been homed since its power-on (statusword bit 15), with the CiA 402 homing methods
      of the EPOS2 run once per power-on with no patient attached.
    hazards: [HAZ-1]
    requirements: [REQ-20]
    where: [hal/can_exo.cpp, hal/can_exo_sequences.cpp, services/device/commissioning.cpp, hal/epos2/homing_setup.cpp]
    status: implemented

  - id: RC-46
    title: The joint's zero and direction through a transmission
    kind: by design
    description: >-
      q = direction x counts / counts-per-radian + home_angle, with the same sign on the
      velocity, the measured current and the current setpoint.
    hazards: [HAZ-1]
    requirements: [REQ-20]
    where: [hal/epos2/drive_config.h, hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-47
    title: The direction checked at homing
    kind: protective measure
    description: >-
      With no patient attached, a small current each way and the sign of the motion compared
      with `direction`: a reversed motor is caught before any session.
    hazards: [HAZ-1]
    requirements: [REQ-20]
    where: [core/runtime/direction_probe.cpp, core/runtime/gravity_check.cpp, services/device/commissioning.cpp]
    status: implemented

  - id: RC-48
    title: The drives on the bus are the commissioned ones
    kind: protective measure
    description: >-
      The commissioning record (identity and serial numbers 0x1018, firmware, homing, the
      drive parameters read back) is stored per station and audited; a session is refused
      when the drives now on the bus do not match it.
    hazards: [HAZ-1, HAZ-21]
    requirements: [REQ-20]
    where: [hal/can_exo.cpp, db/commissioning_repository.cpp, services/records/device_records.cpp, services/session/session_service.cpp]
    status: implemented

  - id: RC-49
    title: A drive's power cycle detected during a session
    kind: protective measure
    description: >-
      A boot-up message from a drive after its start means it was power-cycled (position 0,
      home lost): the safe state with the reason.
    hazards: [HAZ-1, HAZ-5]
    requirements: [REQ-20]
    where: [hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-63
    title: Homing only with nobody in the device
    kind: protective measure
    description: >-
      Homing drives each joint to its limit switch, near its mechanical stop, and the arm to
      its rest posture: it starts only after the user has confirmed that no patient is in the
      device (the command line's --no-patient or its question, the Device page's dialog, whose
      default is Cancel), never while a session runs, and the commissioning record keeps how
      it was confirmed. A stop during the homing ends it at once.
    hazards: [HAZ-1, HAZ-10]
    requirements: [REQ-20]
    where: [app/cli/device_command.cpp, ui/app/device/device_homing_panel.cpp, services/device/device_homing.cpp]
    status: implemented

  - id: RC-50
    title: Stops reach the drives at once
    kind: protective measure
    description: >-
      At a fault or an emergency stop the shutdown and the brake go by asynchronous RPDO2,
      applied on arrival: current zero within one period (category 0); at a normal end the
      brake engages first and the current goes off after its engage delay (category 1);
      RPDO1 is set to 0 mA at either stop.
    hazards: [HAZ-19, HAZ-13]
    requirements: [REQ-21]
    where: [hal/can_exo.cpp, core/runtime/session_loop.cpp]
    status: implemented

  - id: RC-51
    title: The holding brake sequenced
    kind: protective measure
    description: >-
      Enable: operation enabled with the brake engaged, the hold torque applied, then the
      brake released after its delay, then the controller's torque; the safe-state wording
      says what happened to the brake.
    hazards: [HAZ-13, HAZ-3]
    requirements: [REQ-21]
    where: [hal/can_exo_sequences.cpp, core/runtime/session_loop.cpp, core/runtime/session_loop_enable.cpp, hal/simulated_exo.cpp]
    status: implemented

  - id: RC-52
    title: The limit switches read
    kind: protective measure
    description: >-
      The EPOS2's limit-switch inputs (digital inputs 1 and 2, in the execution mask) and
      EMCY 0xFF06/0xFF07 trip the safe state, naming the joint and the side.
    hazards: [HAZ-10, HAZ-1]
    requirements: [REQ-22]
    where: [hal/epos2/epos2_setup.cpp, hal/can_exo_cycle.cpp]
    status: implemented

  - id: RC-53
    title: The bus budget checked before the bus is opened
    kind: by design
    description: >-
      The load of one cycle is computed from the PDO mapping and the bitrate (stuffing
      included) and a mapping or bitrate above the limit is refused naming the figure.
    hazards: [HAZ-5]
    requirements: [REQ-23]
    where: [hal/canopen/bus_budget.cpp, hal/hardware_backend.cpp]
    status: implemented

  - id: RC-54
    title: The drive's own safety parameters written and read back
    kind: protective measure
    description: >-
      At set-up the drive's current limits (0x6410), maximal following error (0x6065),
      quick-stop option (0x605A) and software position limits (0x607D) are written and read
      back, so the drive's own limits are those this file counts on.
    hazards: [HAZ-2, HAZ-21, HAZ-10]
    requirements: [REQ-20]
    where: [hal/epos2/epos2_setup.cpp]
    status: implemented

  # --- Issue 27, first contact ------------------------------------------------------------
  - id: RC-55
    title: The arm held from the first cycle
    kind: by design
    description: >-
      A hold from the device's and the subject's gravity model at the measured posture from
      the first cycle, whatever the controller and its weights, released to the controller
      by a bumpless transfer over the approach; the brake released only once it is applied.
    hazards: [HAZ-3]
    requirements: [REQ-24]
    where: [core/runtime/arm_hold.cpp, core/runtime/session_loop.cpp, core/runtime/session_loop_enable.cpp]
    status: implemented

  - id: RC-56
    title: The latched emergency-stop flag
    kind: protective measure
    description: >-
      The emergency stop is a latched atomic flag beside the mailbox, read before
      `activate()` and first in every cycle; the GUI's and the CLI's stop cannot fail to be
      posted; an emergency stop while preparing never enables the drives.
    hazards: [HAZ-19]
    requirements: [REQ-6]
    where: [core/runtime/command_mailbox.h, core/runtime/session_loop.cpp, core/runtime/session_loop_start.cpp]
    status: implemented

  - id: RC-57
    title: The window watched
    kind: protective measure
    description: >-
      While a GUI session runs the GUI thread beats the session; silence for
      `safety.window_silence` (1 s) makes the smooth stop, ending `ended_early` with "the
      application window stopped responding for N s". The CLI arms no watch.
    hazards: [HAZ-8]
    requirements: [REQ-25]
    where: [ui/app/session/session_worker.cpp, core/runtime/session_loop_window.cpp, core/runtime/command_mailbox.h]
    status: implemented

  - id: RC-58
    title: The station checked before the patient
    kind: protective measure
    description: >-
      At login and on demand (`exorehab-cli station check`, the Device page) a 10 s bare-loop
      check, the CAN interface's state and the drives' presence; a station that stalls past
      the limits is told so in plain words before the session; real-time scheduling and the
      memory lock are granted by the package (the `exorehab` group's limits.d rule) and shown
      before Start; the session's row keeps what it got. Nothing found refuses a session.
    hazards: [HAZ-4]
    requirements: [REQ-26]
    where: [services/station/station_check.cpp, app/cli/station_command.cpp, ui/app/device/device_page.cpp, core/runtime/loop_thread_setup.cpp]
    status: implemented

  # --- Planned: issue 30, honest records and a window that fits ---------------------------
  - id: RC-59
    title: A stopped session recorded as stopped
    kind: information for safety
    description: >-
      A therapist's Stop before the planned end ends with the status `stopped` everywhere it
      is shown, with the exercise delivered against the time planned.
    hazards: [HAZ-17]
    requirements: [REQ-27]
    where: [db/session_repository.cpp]
    status: planned
    issue: 30

  - id: RC-60
    title: One clock for every time shown
    kind: information for safety
    description: >-
      The state bar, the event list, the audit row and the PDF give an event the same time,
      the exercise clock; the PDF's counts match History's.
    hazards: [HAZ-17]
    requirements: [REQ-27]
    where: [ui/app/session/session_state_bar.cpp]
    status: planned
    issue: 30

  - id: RC-61
    title: The window fits the screen, the emergency stop always on it
    kind: protective measure
    description: >-
      The main window fits a 1366x768 screen with the state and the EMERGENCY STOP visible in
      every state, the result card included; the window never grows by itself.
    hazards: [HAZ-18]
    requirements: [REQ-6]
    where: [ui/app/window/main_window.cpp]
    status: planned
    issue: 30

  - id: RC-62
    title: The assessment stops at the patient's end-feel
    kind: protective measure
    description: >-
      The passive stretch assessment ends each stretch where the patient's resistance rises
      (the end-feel), not at the range allowed.
    hazards: [HAZ-12]
    requirements: [REQ-3]
    where: [core/exercise/assessment_protocol.cpp]
    status: planned
    issue: 30
