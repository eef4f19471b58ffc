# The device's own limits: the risk controls that are not in the software (IEC 62304 4.3
# "risk control measures external to the software system"), so that a clinical engineer
# knows what the software does not cover. The hazards' figures after their controls
# (hazards.yaml) count on these: a station without them does not reach those figures.
# `provided_by`: drives (the EPOS2's firmware, configured by the software), mechanics (the
# exoskeleton), electrical (the power and stop circuit), clinic (its people and procedures).

external_controls:
  - id: EXT-1
    title: The drives' own current limit
    provided_by: drives
    what: >-
      Each EPOS2 clamps its current to its output current limit (0x6410) whatever the master
      commands, which bounds the joint torque (12 A: 41.7 N m shoulder, 26.1 N m elbow with
      the shipped gears). The limit must be sized for the patients treated: it is the last
      bound on a runaway torque or a spasm fought.
    software_part: >-
      The software clamps its own setpoint to drives.yaml's current_limit (RC-6); writing
      the drive's limit and reading it back is planned (RC-54, issue 26).
    hazards: [HAZ-2, HAZ-12, HAZ-19]

  - id: EXT-2
    title: The drives watch the master's heartbeat
    provided_by: drives
    what: >-
      The drive's heartbeat consumer (0x1016) stops it by itself (quick stop, Fault, current
      off) 50 ms after the master's last heartbeat: the control of a killed, hung or stalled
      PC, independent of the PC.
    software_part: The software configures it and reads it back at every set-up (RC-21).
    hazards: [HAZ-6, HAZ-4, HAZ-8, HAZ-19]

  - id: EXT-3
    title: The drives' following-error and position limits
    provided_by: drives
    what: >-
      The drive faults on its own maximal following error (0x6065) and software position
      limits (0x607D); effective only in the modes that use them and once homed.
    software_part: Written and read back at set-up (planned, RC-54, issue 26).
    hazards: [HAZ-1, HAZ-10]

  - id: EXT-4
    title: Mechanical end stops
    provided_by: mechanics
    what: >-
      Each joint has mechanical stops at the ends of the device's range, with covers so that
      no finger or skin can be caught between a link, a cuff and a stop; they hold whatever
      the software and the drives do.
    hazards: [HAZ-1, HAZ-2, HAZ-9, HAZ-10]

  - id: EXT-5
    title: Limit switches before the stops
    provided_by: mechanics
    what: >-
      A limit switch on each joint a little inside each mechanical stop, wired to the
      drive's limit-switch inputs so that the drive faults by itself when one is reached.
    software_part: Read and reported by the software (planned, RC-52, issue 26).
    hazards: [HAZ-1, HAZ-10]

  - id: EXT-6
    title: A fail-safe holding brake
    provided_by: mechanics
    what: >-
      Each joint's brake is spring-applied and released by power, so that it holds the arm
      when the supply fails or the drive is off.
    software_part: The enable and stop sequences command it (planned, RC-50 and RC-51, issue 26).
    hazards: [HAZ-13, HAZ-3, HAZ-5]

  - id: EXT-7
    title: A wired emergency stop that cuts the drives' power
    provided_by: electrical
    what: >-
      A hardware emergency-stop button within the therapist's reach (and one the patient can
      press if able) that removes the drives' power through a safety relay, stop category 0
      (IEC 60204-1), without the software; the brakes then hold the arm. It is the control
      of every failure of the software itself, the frozen window and a stop not applied.
    hazards: [HAZ-2, HAZ-6, HAZ-7, HAZ-8, HAZ-12, HAZ-18, HAZ-19]

  - id: EXT-8
    title: Adjustable links and fitting
    provided_by: mechanics
    what: >-
      Link lengths and cuffs adjustable to the patient, so that the device's axes can be
      aligned with the shoulder and elbow.
    hazards: [HAZ-11]

  - id: EXT-9
    title: A trained therapist, present for the whole session
    provided_by: clinic
    what: >-
      The therapist is trained on the device, fits and aligns it before each session, checks
      the subject code in the header against the patient before Start, sets the subject's
      range of motion from their own examination, stays within reach of the emergency stop
      for the whole session, watches the patient for pain or spasm, and logs out or locks
      the station when leaving it.
    hazards: [HAZ-11, HAZ-12, HAZ-16, HAZ-18, HAZ-9, HAZ-3]

  - id: EXT-10
    title: A clinical engineer commissions the station
    provided_by: clinic
    what: >-
      drives.yaml and the configuration match the device's mechanics (gears, encoders,
      torque constants, current limits), the station runs its real-time loop with the
      privileges it needs, the CAN bus is the device's own, and the software is installed
      from the released package.
    hazards: [HAZ-21, HAZ-7, HAZ-4, HAZ-1]

  - id: EXT-11
    title: Clinical review of the records
    provided_by: clinic
    what: >-
      Therapy decisions are made by the clinician from the whole record and the patient's
      examination, not from one figure of a report; backups of the database are kept.
    hazards: [HAZ-15, HAZ-17]
