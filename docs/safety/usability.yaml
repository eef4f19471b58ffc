# The usability engineering file (IEC 62366-1): who uses ExoRehab, where, and the use
# errors its screens guard against, each with the hazards it could lead to and the risk
# controls of the user interface that answer it. Those controls' tests (their `verifies:`
# tags) are the evidence; build/safety/traceability.md lists each use error with the
# verdict of its controls in the last run. The summative evaluation with real therapists
# (IEC 62366-1 5.9) is the clinic's and is not in this repository.

context:
  intended_use: >-
    Passive-motion rehabilitation of the shoulder and elbow (flexion in the sagittal plane)
    of adult patients after stroke or injury, with a 2-DOF upper-limb exoskeleton, under a
    physiotherapist's supervision, in a clinic; and a passive stretch assessment of the
    joints' stiffness.
  users: >-
    Physiotherapists trained on the device (the therapist role): they pick the subject and
    the exercise, start, pause and stop sessions, write notes and read reports.
    Administrators (clinical engineers or lead therapists) also manage accounts, archive
    subjects and read the audit trail. Users are not engineers: words on the screen are the
    therapist's, in English or French.
  use_environment: >-
    A treatment room; the station's screen beside the patient, at least 1366x768; the
    therapist's attention divided between the patient and the screen; the wired emergency
    stop within reach (device-limits.yaml EXT-7); sessions of up to about 30 minutes.
  safety_related_interface: >-
    The EMERGENCY STOP button and the Escape and F12 keys, the banner over other pages and
    the lock screen's stop; Start, Pause, Stop; the state bar (state, exercise time); the
    subject and exercise named in the header; the refusals of an exercise or a field; the
    end reasons and events; the reports' notices.
  known_use_problems: >-
    From the issues' own trials as a new user: the window taller than a 1000 px screen hid
    the emergency stop (issue 30); a Stop recorded as completed (issue 30); engineering words
    on the Session page (issue 31).

use_errors:
  - id: UE-1
    task: Stop the session at once
    use_error: >-
      The therapist looks for the emergency stop on the Session page while another page is
      open, or the lock screen is shown.
    guard: >-
      Escape and F12 stop the session from every page; a banner over the other pages
      carries the emergency stop; the lock screen shows its own; the window will fit the
      screen with the stop always on it (issue 30).
    hazards: [HAZ-18, HAZ-19]
    controls: [RC-9, RC-8, RC-61]

  - id: UE-2
    task: Choose or make an exercise
    use_error: >-
      An exercise beyond the subject's range or faster than the limits is chosen or typed
      (a centre or amplitude in the wrong unit, an exercise made for another subject).
    guard: >-
      It is refused naming the joint, its figure and the allowed one in degrees, and how to
      fix it (reduce the amplitude or the frequency); the session checks it again.
    hazards: [HAZ-9, HAZ-20, HAZ-18]
    controls: [RC-24, RC-43]

  - id: UE-3
    task: Select the patient
    use_error: The wrong subject is selected.
    guard: >-
      The header names the subject's code and the exercise; codes are unique; an archived
      subject cannot be run; the therapist checks the code against the patient (EXT-9).
    hazards: [HAZ-18, HAZ-14]
    controls: [RC-44, RC-40]

  - id: UE-4
    task: Start from the learned weights
    use_error: The weights of an aborted or unfinished session are reused without knowing it.
    guard: >-
      Only a completed session's set is offered by default; an unfinished one is marked as
      such and used only when picked on purpose.
    hazards: [HAZ-14]
    controls: [RC-29]

  - id: UE-5
    task: Close the application
    use_error: The window is closed while a session runs with the patient in the device.
    guard: >-
      It asks first; confirmed, the session stops smoothly and returns to rest before the
      window closes.
    hazards: [HAZ-18]
    controls: [RC-11]

  - id: UE-6
    task: Leave the station for a moment
    use_error: The therapist leaves the station logged in.
    guard: >-
      The window locks after the idle time; a running session goes on under the lock with
      its emergency stop; only its user or an administrator unlocks.
    hazards: [HAZ-16, HAZ-18]
    controls: [RC-37, RC-9]

  - id: UE-7
    task: Understand why a session stopped or was refused
    use_error: A refusal or a fault is not understood and the session is started again as it was.
    guard: >-
      Every refusal, fault, event and end reason in plain words in the interface's language,
      each faulty field with its own message next to it.
    hazards: [HAZ-18]
    controls: [RC-43]

  - id: UE-8
    task: Enter a subject's data
    use_error: A body mass or height mistyped (out of range, another subject's).
    guard: Implausible values are refused next to their field with the allowed range.
    hazards: [HAZ-21, HAZ-18]
    controls: [RC-40, RC-43]

  - id: UE-9
    task: Read a report or the history
    use_error: >-
      An aborted, interrupted or stopped session's figures are read as those of a complete
      one; an impedance without enough data is read as a measurement.
    guard: >-
      A red notice on an unfinished session, recomputed figures marked, the reason instead
      of a number; stopped sessions shown as stopped (issue 30).
    hazards: [HAZ-17]
    controls: [RC-41, RC-42, RC-59]

  - id: UE-10
    task: Log in
    use_error: A weak or shared password; repeated guessing.
    guard: >-
      The password rules said in plain words with the figure; the lock-out after five
      failures, with its minutes left; a therapist sees the administrators' actions
      disabled with the reason.
    hazards: [HAZ-16]
    controls: [RC-35, RC-36]

  - id: UE-11
    task: Start a session
    use_error: Start is pressed with the arm away from the exercise's start.
    guard: >-
      The session first moves the arm from where it is to the start, slowly, shown as
      "Moving to the start position" with its estimated time; its path is checked first.
    hazards: [HAZ-20]
    controls: [RC-25]
