# Hazards (ISO 14971 5.4 and 5.5): for each, the source of harm, the sequences of events that
# lead to the hazardous situation, the harm, its severity and the probability of that harm
# before and after the risk controls, on the scales of risk-policy.yaml.
#
# For a cause in the software, the failure itself is taken as certain (IEC/TR 80002-1):
# `probability_before` is how likely the harm is once it happens, with no control at all;
# `probability_after` counts every control that answers the hazard, in the software
# (risk-controls.yaml, implemented or planned) and outside it (device-limits.yaml). Where a
# planned control is needed for the figure after, the matrix says the hazard is open.
#
# The controls name the hazards they answer; scripts/check-traceability.sh checks that every
# hazard has one and that no residual risk is unacceptable. Ids are allocated here on main:
# work merged later takes the next free number and never reuses one.
#
# The device: a 2-DOF upper-limb exoskeleton (shoulder and elbow flexion in the sagittal
# plane) on two maxon EPOS2 drives; with the shipped drives.yaml the actuators reach
# 41.7 N m at the shoulder and 26.1 N m at the elbow (12 A), 2 rad/s in the plant's limits.

hazards:
  - id: HAZ-1
    title: Wrong joint zero or direction
    hazard: The actuated joints' motion, commanded from a joint angle that is not the arm's.
    sequence:
      - >-
        The EPOS2's encoders are incremental: a real drive reads 0 at power-on wherever the
        arm is. Without homing the software takes that 0 as the joint's zero, so every range
        of motion, the approach's target and the exercise are shifted by the posture at
        power-on.
      - >-
        A motor wired the other way round, or a direction set wrong in drives.yaml: the
        controller's correction pushes the joint away from its target (positive feedback)
        until a limit trips.
      - A drive power-cycled during a session reads 0 again and has lost its home.
      - >-
        The drives on the bus are not the ones commissioned (a drive swapped for another, a
        station's drives.yaml for another device).
    situation: >-
      The exoskeleton takes the patient's shoulder or elbow to angles other than those the
      therapist allowed, possibly beyond the patient's range, at up to the velocity limit.
    harm: >-
      Over-stretch of the joint: a sprain, a dislocated or subluxed shoulder, a torn ligament
      or tendon; pain.
    severity: 4
    probability_before: 4
    probability_after: 2
    residual: >-
      The supervisor's limits act on the same angle, so they cannot see a wrong zero: the
      drives' homing once per power-on, the motor check and the direction against gravity
      at commissioning, the refusal of an unhomed or uncommissioned drive (RC-45 to RC-49),
      with the mechanical end stops and limit switches, answer it. Left: a home_angle
      measured wrong at commissioning (the file's figure is the clinical engineer's), which
      no software check can see; the commissioning procedure (README) has a goniometer check
      of the rest posture for it.

  - id: HAZ-2
    title: Runaway torque
    hazard: The actuators' torque (up to 41.7 N m at the shoulder, 26.1 N m at the elbow).
    sequence:
      - >-
        A controller defect, unsuitable gains or an adaptive estimate that diverges commands
        a torque far from what the motion needs.
      - >-
          A non-finite value (NaN, infinity) in a computation or a measurement reaches the
          torque command.
      - >-
        A corrupt position (an encoder jump, a malformed or foreign frame) makes the
        controller answer a motion that did not happen.
      - The torque command exceeds what the drives and the gears were sized for.
    situation: >-
      A joint accelerates the patient's arm quickly, possibly to the end of its range, or
      holds it against the end with full torque.
    harm: >-
      An impact, a hyper-extension, a sprain or dislocation; a fracture of a fragile
      (osteoporotic) limb.
    severity: 4
    probability_before: 4
    probability_after: 2
    residual: >-
      A trip removes the torque within one control period, but the arm moves in the time
      the limits take to trip: the tracking error (0.6 rad), the velocity (2.5 rad/s) and
      the persistent saturation (1 s) bound a runaway, the drives' own current limit bounds
      its torque, and the clinic's wired emergency stop covers a failure of the trip itself.
      The benefit of actively assisted motion outweighs what is left.

  - id: HAZ-3
    title: A sag at enable
    hazard: Gravity on the patient's arm and the exoskeleton's links, with no holding torque.
    sequence:
      - >-
        With the paper's NN-ITSM every weight starts at zero and adaptation is frozen while
        ||s|| < delta, so the first torque after enable is zero: the forearm falls about 15
        degrees in 0.1-0.5 s at up to 2.3 rad/s, just under the velocity trip (issue 27's
        figures), at the start of every cold session.
      - The brake is released before a holding torque is applied.
    situation: The patient's forearm drops suddenly as the session starts.
    harm: >-
      A jolt to the elbow and shoulder of a weak or spastic arm, a stretch reflex or spasm,
      pain; further subluxation of a flaccid hemiplegic shoulder.
    severity: 3
    probability_before: 5
    probability_after: 2
    residual: >-
      The hold from the first cycle and the brake released only once it is applied (RC-55,
      RC-51): the peak tracking error from enable to the end is under 2 degrees for every
      controller and subject simulated, under 4 with segments 30 % off the tables (issue 27's
      figures). Left: a patient far from Winter's tables, and a cold NN-ITSM that never
      learns, carried by the hold for the whole session (it is recorded).

  - id: HAZ-4
    title: A stall of the control loop
    hazard: The last torque, held by the drives while the loop does not run.
    sequence:
      - >-
        The PC stalls 5-50 ms now and then (scheduling, page faults, another process, a
        virtual machine's host); the drives hold the last current meanwhile.
      - >-
        The real-time thread runs without real-time priority or locked memory (not granted
        on a stock station), so such stalls are frequent.
      - An allocation, a lock, a log line or I/O on the real-time thread blocks it.
    situation: >-
      The arm is driven by a stale torque while it moves; when the loop resumes the controller
      meets a jump in error.
    harm: An unexpected push or drop of the arm; a strain.
    severity: 2
    probability_before: 4
    probability_after: 2

  - id: HAZ-5
    title: Loss of a drive or of the bus
    hazard: The joints' torque and their feedback, one of them lost.
    sequence:
      - A drive faults (over-current, following error), resets, or loses its supply.
      - A CAN cable is cut or unplugged, the controller goes bus-off, the interface goes down.
      - >-
        The drives' TPDOs stop coming or come late, because a drive stopped answering SYNC or
        the bus cannot carry the cycle's frames at its bitrate.
      - The software goes on commanding the other joint, or acts on stale feedback.
    situation: >-
      One joint loses torque (it falls onto its brake) while the other goes on moving, or both
      act on stale angles.
    harm: The arm or forearm drops; the joints move against each other; a jolt, a strain, a bruise.
    severity: 3
    probability_before: 4
    probability_after: 2

  - id: HAZ-6
    title: The application killed or hung
    hazard: The drives' last current, with no master left to change it.
    sequence:
      - >-
        The process is killed (a crash, the out-of-memory killer, a user) or hangs (a
        deadlock, a stopped process) with the drives enabled and a current set.
    situation: The drives keep applying the last current, nobody controlling it.
    harm: The arm pushed to the end of its range by the last torque; a sprain.
    severity: 4
    probability_before: 4
    probability_after: 1

  - id: HAZ-7
    title: A second master on the bus
    hazard: Commands from two masters mixed at the same drives.
    sequence:
      - A second ExoRehab session on the same PC opens the same CAN interface.
      - >-
        Another PC on the same bus (a second station, a bench tool) sends SYNC, RPDOs, SDO
        or NMT to the same drives.
      - >-
        Two stations of one clinic server start a session of the same subject, or on the
        same drives.
    situation: >-
      Two controllers' torques mix at the drives; one master's stop is undone by the other's
      next command.
    harm: Unexpected motion, as a runaway torque.
    severity: 4
    probability_before: 3
    probability_after: 1

  - id: HAZ-8
    title: A frozen window
    hazard: The session's motion, with the stop controls on a window that does not respond.
    sequence:
      - >-
        The GUI thread blocks (a slow disk, a dialog, a deadlock) while the session runs on
        its own thread: the buttons and keys do not respond, and nothing watches the GUI
        thread (the watchdog is fed by the service thread).
    situation: >-
      The therapist cannot stop the session from the screen when the patient needs it stopped.
    harm: The exercise continues while the patient is in pain or in a spasm; a strain, pain.
    severity: 3
    probability_before: 3
    probability_after: 1

  - id: HAZ-9
    title: An exercise beyond the subject's range
    hazard: The exoskeleton's motion, past the joint's range the therapist allowed.
    sequence:
      - >-
        An exercise's centre or amplitude takes a joint past the subject's range of motion (a
        typo, an exercise made for another subject, degrees read as radians).
      - The approach from the measured posture to the exercise's start passes outside the range.
      - The subject's range was never narrowed from the device's.
    situation: The device moves the patient's joint beyond its safe range.
    harm: >-
      An over-stretch, a sprain, a subluxed or dislocated shoulder, a torn ligament or tendon;
      pain.
    severity: 4
    probability_before: 4
    probability_after: 1

  - id: HAZ-10
    title: Pinching at the end stops
    hazard: The links closing against their mechanical stops.
    sequence:
      - >-
        A joint reaches its mechanical end stop (a wrong zero, a range set to the device's
        whole range, a runaway) with the skin, a finger or soft tissue between the link,
        the cuff and the stop.
      - The limit switches before the stops are not read.
    situation: A body part caught between moving parts near a mechanical stop.
    harm: Pinched skin, a bruise, a crushed finger.
    severity: 3
    probability_before: 3
    probability_after: 1

  - id: HAZ-11
    title: The exoskeleton's joints misaligned with the patient's
    hazard: Forces between the cuffs and the limb when the axes do not coincide.
    sequence:
      - >-
        The exoskeleton's axes are not aligned with the patient's shoulder and elbow (link
        lengths or cuffs set for another patient, the patient slid in the seat).
      - >-
        The software's model takes the upper arm's length from the subject's height, so a
        misfit is not seen in the model.
    situation: Every motion shears and presses the patient's joint and skin under the cuffs.
    harm: Skin abrasion, a pressure mark, joint pain, a strain.
    severity: 3
    probability_before: 3
    probability_after: 2

  - id: HAZ-12
    title: A spasm fighting the device
    hazard: The actuators' torque against the patient's own muscles.
    sequence:
      - >-
        The patient's muscles contract (spasticity, a stretch reflex to a fast motion, pain)
        against the motion, and the adaptive controller raises the torque to keep tracking.
      - The assessment stretches each joint to the range allowed whatever the patient's end-feel.
    situation: The device forces a joint against a contracting muscle.
    harm: A muscle or tendon strain, pain, more spasm; in the worst case a tear.
    severity: 3
    probability_before: 4
    probability_after: 2

  - id: HAZ-13
    title: Power lost, and the brake
    hazard: Gravity on the arm when the motors lose torque; the brake's engagement.
    sequence:
      - >-
          The mains or the drives' supply fails during a session; the arm falls until the
          holding brake holds it.
      - >-
        The brake is not sequenced by the software: released before a holding torque is
        applied, or the current taken off before the brake holds (the safe-state event says
        "brakes on" without commanding them).
      - >-
        At every stop the drives keep the last current until their heartbeat watch faults
        them 50 ms later, then drop the arm onto the brake, because the shutdown is a
        synchronous RPDO that no SYNC follows (issue 26).
    situation: The arm drops at a power loss and at stops.
    harm: >-
      A jolt to the elbow or shoulder; the forearm falls on the patient's lap or the device; a
      bruise; subluxation of a flaccid shoulder.
    severity: 3
    probability_before: 4
    probability_after: 2

  - id: HAZ-14
    title: Wrong learned weights reused
    hazard: A controller started from a model that is not of this arm.
    sequence:
      - >-
          The learned weights of another subject, or of a session that ended in a fault,
          are loaded as a warm start.
      - >-
          A weights blob of another controller or other network sizes, or a damaged one,
          is read as if it fitted.
      - A set holding a non-finite value is saved and reused.
    situation: >-
      The controller starts with a torque bias: a push or drop at the start of the session.
    harm: A jolt or a strain; at worst as a runaway torque.
    severity: 3
    probability_before: 3
    probability_after: 1

  - id: HAZ-15
    title: A corrupt or lost record
    hazard: The session's record, wrong or missing.
    sequence:
      - The database file is removed, replaced or moved during a session.
      - The disk is full; the process is killed before the last chunk of the log is committed.
      - >-
          A chunk of the log is damaged on disk; a file of another program or of a newer
          version is opened as ours.
    situation: >-
      The clinician plans the next therapy from a history that is not what happened, or a
      session that went wrong leaves no trace to investigate.
    harm: A wrong or delayed therapy decision; an incident that cannot be investigated.
    severity: 3
    probability_before: 3
    probability_after: 1

  - id: HAZ-16
    title: An unauthorised user
    hazard: >-
      The device's functions and the patients' data, in the hands of someone without the
      right.
    sequence:
      - >-
          Someone without the training or the role runs a session, changes a subject's
          range of motion or an exercise.
      - The station is left logged in; a password is guessed; an account is shared.
      - The audit trail is edited to hide a change; patient data is read from the database file.
    situation: >-
      A session with wrong settings by someone who cannot judge them; a change nobody can
      trace; the patients' data disclosed.
    harm: >-
      As an exercise beyond the range (a sprain, a dislocation) at worst; a breach of the
      patient's privacy.
    severity: 4
    probability_before: 3
    probability_after: 1

  - id: HAZ-17
    title: A wrong figure in a report
    hazard: A clinical decision based on figures that are not the patient's.
    sequence:
      - >-
        A report or export computes a figure from the wrong samples, presents an unfinished
        session as complete or a stopped one as completed (issue 30), or shows a joint
        impedance fitted from too little motion as a number.
      - Times disagree between the state bar, the events, the audit and the PDF (issue 30).
    situation: The clinician reads a progress, a dose or an impedance that is not the patient's.
    harm: A wrong therapy decision (a progression too fast or too early, a deterioration missed).
    severity: 3
    probability_before: 3
    probability_after: 1

  - id: HAZ-18
    title: A use error on a screen
    hazard: The session doing what the therapist did not mean, or not stopped when it must be.
    sequence:
      - >-
          The therapist cannot find the emergency stop (another page open, the lock screen
          shown, the window larger than the screen).
      - >-
          A refusal or a fault in engineering words is not understood, and the session is
          started again as it was.
      - The wrong subject or exercise is selected; a value is typed in the wrong unit.
      - >-
          The window is closed, or the therapist logs out, during a session with the
          patient in the device.
    situation: >-
      A session runs with settings the therapist did not intend, or goes on when it should
      stop.
    harm: >-
      As an exercise beyond the range or a spasm fought: a strain, a sprain.
    severity: 4
    probability_before: 3
    probability_after: 2
    residual: >-
      The software's limits hold whatever is selected, but they are the selected subject's:
      choosing the wrong subject stays possible. The clinic's procedure (EXT-9) has the
      therapist check the code in the header against the patient before Start.

  - id: HAZ-19
    title: The stop not heard, or not applied
    hazard: The motion going on after a stop was asked for.
    sequence:
      - >-
        The emergency stop is dropped because the mailbox to the real-time thread is full
        (64 commands queued) and the page ignores the failure (issue 27).
      - >-
          An emergency stop pressed while the session prepares still enables the drives
          for a cycle (issue 27).
      - >-
        The safe state's shutdown is a synchronous RPDO sent after the last SYNC: real
        drives never apply it and keep the last current until their own heartbeat watch
        faults them 50 ms later (issue 26).
    situation: The therapist presses the emergency stop, or a limit trips, and the arm keeps moving.
    harm: As a runaway torque, for longer than the controls assume.
    severity: 4
    probability_before: 3
    probability_after: 1

  - id: HAZ-20
    title: A motion too fast or abrupt for the patient
    hazard: The joints' acceleration.
    sequence:
      - >-
          An exercise faster than the velocity or acceleration limits, or a ramp-in too
          short for them.
      - A step in the desired position at the start, at a resume or at a stop.
      - The arm jerked from where it is to the exercise's start.
    situation: The joint is accelerated abruptly.
    harm: A jolt, a stretch reflex or spasm, a strain.
    severity: 3
    probability_before: 4
    probability_after: 1

  - id: HAZ-21
    title: A wrong safety configuration
    hazard: A safety limit that does not act as this file assumes.
    sequence:
      - >-
        A config file with a key misspelt (and so ignored), a wrong type or value (a limit of
        0 or absurdly high), or a control gap longer than the drives' heartbeat timeout.
      - >-
        The drive configuration does not match the mechanics (gear ratio, encoder, torque
        constant, current limit), so angles and torques are scaled wrongly.
      - A test fault injection (`--inject`) left on a station's command line.
    situation: A limit trips too late or not at all; the angles or torques are not what they seem.
    harm: As a runaway torque or an exercise beyond the range.
    severity: 4
    probability_before: 3
    probability_after: 2
    residual: >-
      Every value is checked against its type and range, and the session records the
      configuration it ran with; whether the numbers match the mechanics is checked only at
      commissioning (issue 26's record of the drives' identity and parameters, planned) and
      by the clinical engineer. The desktop entry starts exorehab without --inject.
