# Software requirements (IEC 62304 5.2), the safety-relevant ones: what the software must do
# so that the hazards of hazards.yaml stay where that file says. `safety: true` (the
# default) makes scripts/check-traceability.sh require a test that passed: tagged with the
# requirement itself (`// verifies: REQ-n`) or with a risk control that realises it
# (risk-controls.yaml, `requirements:`). Planned requirements name the issue that implements
# them. Ids are allocated here on main: later work takes the next free number.

requirements:
  - id: REQ-1
    title: Within the subject's range of motion
    text: >-
      The software shall keep each joint within the subject's allowed range of motion: it
      shall refuse an exercise or an approach whose motion leaves it before the drives are
      enabled, and put the device in the safe state when a joint goes beyond it by more than
      the margin.
    hazards: [HAZ-9, HAZ-10]
    status: implemented

  - id: REQ-2
    title: No motion faster or more abrupt than allowed
    text: >-
      The software shall refuse an exercise beyond the velocity and acceleration limits,
      move without a step in position, velocity or acceleration at a start, a pause, a
      resume or a stop, and put the device in the safe state when a joint exceeds the
      velocity limit.
    hazards: [HAZ-20, HAZ-2]
    status: implemented

  - id: REQ-3
    title: Bounded torque
    text: >-
      The software shall never command a torque beyond the actuator's current limit, and
      shall put the device in the safe state when the torque stays at the limit or the
      tracking error exceeds its limit.
    hazards: [HAZ-2, HAZ-12]
    status: implemented

  - id: REQ-4
    title: No non-finite value reaches the drives
    text: >-
      The software shall put the device in the safe state when a measured or computed value
      of the control cycle is not finite, and shall never send or store one.
    hazards: [HAZ-2]
    status: implemented

  - id: REQ-5
    title: The safe state at once
    text: >-
      On a trip, a fault or an emergency stop the software shall command zero torque and
      disable the drives within one control period (three on CAN, to the drives' state), and
      keep them so until the next set-up.
    hazards: [HAZ-2, HAZ-5]
    status: implemented

  - id: REQ-6
    title: The emergency stop, always
    text: >-
      An emergency stop shall reach the safe state from every state of a session, from every
      page of the window and from the lock screen.
    hazards: [HAZ-19, HAZ-18]
    status: implemented

  - id: REQ-7
    title: Timing faults judged in time
    text: >-
      The software shall measure the gap between torque commands on the wall clock, warn of
      a stall, end the exercise smoothly on a long gap and go to the safe state on a second
      one or a sustained loss of rate, always before the drives' own watch; the real-time
      path shall not allocate, lock or log.
    hazards: [HAZ-4]
    status: implemented

  - id: REQ-8
    title: The drives and the bus supervised
    text: >-
      The software shall put the device in the safe state within three control periods when
      a drive is lost, faults, reports an emergency, stops sending its feedback, jumps in
      position, or the bus goes off; it shall decode each drive's state from its statusword.
    hazards: [HAZ-5]
    status: implemented

  - id: REQ-9
    title: The drives stop when the master does
    text: >-
      The software shall make each drive watch its heartbeat, and verify that it does, so
      that the drives stop by themselves when the application is killed, hangs or stalls.
    hazards: [HAZ-6]
    status: implemented

  - id: REQ-10
    title: One master per bus
    text: >-
      The software shall refuse to drive a CAN bus that another ExoRehab session on this
      machine, or another master on the wire, already drives, before it sends anything.
    hazards: [HAZ-7]
    status: implemented

  - id: REQ-11
    title: A session starts where the arm is
    text: >-
      A session shall move from the measured posture to the exercise's start without a step
      and no faster than the approach speed; the paper's step start shall be refused away
      from the start posture.
    hazards: [HAZ-20]
    status: implemented

  - id: REQ-12
    title: An orderly end
    text: >-
      A stop, the end of the exercise or closing the window during a session shall slow the
      arm to a hold and return it to rest before the session ends.
    hazards: [HAZ-20, HAZ-18]
    status: implemented

  - id: REQ-13
    title: The right learned weights or none
    text: >-
      The software shall start a controller only from weights of the same subject and of a
      fitting controller, from a completed session unless another was chosen on purpose, and
      refuse a damaged or non-finite set.
    hazards: [HAZ-14]
    status: implemented

  - id: REQ-14
    title: Every session's record kept, or its loss told
    text: >-
      The software shall keep every session's log, events, configuration and end, rescue
      them when the database goes away, mark a session of a dead process interrupted,
      refuse damaged data, and never open a file that is not its own database of a known
      version.
    hazards: [HAZ-15]
    status: implemented

  - id: REQ-15
    title: A tamper-evident trail of who did what
    text: >-
      Every action on a subject, a session, an export or an account shall be recorded with
      its user in a trail where any change of recorded history is detected.
    hazards: [HAZ-16]
    status: implemented

  - id: REQ-16
    title: Only authorised users
    text: >-
      Once a database has an account, every action shall need a login with a password of the
      policy, gated by the user's role; repeated failures lock the account; an idle station
      locks; the data files are readable by their user only.
    hazards: [HAZ-16]
    status: implemented

  - id: REQ-17
    title: Reports tell what happened
    text: >-
      Reports and exports shall show only recorded data, mark sessions that did not complete
      and figures recomputed, give the reason instead of a number when the data cannot
      support one, and be written whole or not at all.
    hazards: [HAZ-17]
    status: implemented

  - id: REQ-18
    title: Configuration checked
    text: >-
      Every configuration, exercise, subject and drive file shall be checked key by key
      (unknown, type, value, and the limits' relations) and refused naming the file, the line
      and the key; each session shall record the configuration it ran with.
    hazards: [HAZ-21]
    status: implemented

  - id: REQ-19
    title: The screen speaks the therapist's language
    text: >-
      Refusals, faults, events and ends shall be worded in plain words in the interface's
      language, and the selected subject and exercise shall be named on the window.
    hazards: [HAZ-18]
    status: implemented

  - id: REQ-20
    title: The joints' zero and direction known
    text: >-
      The software shall drive a joint only after its drive was homed since its power-on,
      its direction checked and its drives matched with the commissioning record, and shall
      compute every angle, velocity and torque through the joint's transmission.
    hazards: [HAZ-1]
    status: implemented

  - id: REQ-21
    title: The stop reaches the drives; the brake sequenced
    text: >-
      A stop shall reach the drives within one period whatever the PDO transmission type, and
      the holding brake shall be engaged and released in the order that keeps the arm held.
    hazards: [HAZ-19, HAZ-13]
    status: implemented

  - id: REQ-22
    title: The limit switches heard
    text: The software shall put the device in the safe state when a limit switch is reached.
    hazards: [HAZ-10]
    status: implemented

  - id: REQ-23
    title: A bus that carries the cycle
    text: >-
      The software shall refuse a PDO mapping and bitrate whose cycle does not fit the bus's
      budget, before the bus is opened.
    hazards: [HAZ-5]
    status: implemented

  - id: REQ-24
    title: The arm held from the first cycle
    text: >-
      Whatever the controller and its weights, the arm shall be held against gravity from
      the first cycle after enable, and handed to the controller without a bump.
    hazards: [HAZ-3]
    status: implemented

  - id: REQ-25
    title: The window watched
    text: A GUI session shall stop smoothly when the window stops responding.
    hazards: [HAZ-8]
    status: planned
    issue: 27

  - id: REQ-26
    title: The station checked before the patient
    text: >-
      The station's timing, its real-time privileges, the CAN interface and the drives shall
      be checked before a patient is attached, and a failing figure told in plain words.
    hazards: [HAZ-4]
    status: planned
    issue: 27

  - id: REQ-27
    title: Honest records
    text: >-
      A session stopped by the therapist shall be recorded and shown as stopped with the
      exercise delivered against the time planned, and every time shown for an event shall
      be the same.
    hazards: [HAZ-17]
    status: planned
    issue: 30
