# The Qt-free application layer, shared by the CLI and the GUI (no Qt anywhere below here).
# session/: resolving a run, the hardware behind it, running a (recorded) session.
add_subdirectory(session)
# device/: commissioning a device with no patient attached (the direction check, the drives'
# homing, the move to rest); part of exorehab_services, since `--home` runs it before a session.
add_subdirectory(device)
# station/: the station checked before the patient: the bare loop's timing, the real-time
# set-up, the CAN interface and the drives' presence (issue 27); part of exorehab_services.
add_subdirectory(station)
# report/: a stored session's data for its report and plots (loaders, digest, series).
add_subdirectory(report)
# accounts/: roles, passwords (Argon2id), logins and lock-outs, the permission check.
add_subdirectory(accounts)
# records/: the audited edits and exports (permission, change and audit row together).
add_subdirectory(records)
# impedance/: the patient's joint impedance: fitted from a recorded log (exorehab_estimate), and
# of recorded sessions: stored at their end, fitted again, the
# assessment of a stored subject (issue 21).
add_subdirectory(impedance)
