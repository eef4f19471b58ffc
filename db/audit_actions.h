#pragma once
// The audit trail's action names (stored: keep them) and object types.
namespace exo::db::audit_action {

inline constexpr const char* kLogin = "login";
inline constexpr const char* kLoginFailed = "login.failed";
inline constexpr const char* kLockout = "login.lockout";
inline constexpr const char* kLogout = "logout";
inline constexpr const char* kLock = "lock";
inline constexpr const char* kSubjectCreate = "subject.create";
inline constexpr const char* kSubjectEdit = "subject.edit";
inline constexpr const char* kSubjectArchive = "subject.archive";
inline constexpr const char* kSubjectUnarchive = "subject.unarchive";
inline constexpr const char* kSubjectRemove = "subject.remove";  // undoing its creation
inline constexpr const char* kExerciseCreate = "exercise.create";
inline constexpr const char* kExerciseEdit = "exercise.edit";
inline constexpr const char* kExerciseRemove = "exercise.remove";  // undoing its creation
inline constexpr const char* kSessionStart = "session.start";
inline constexpr const char* kSessionPause = "session.pause";
inline constexpr const char* kSessionResume = "session.resume";
inline constexpr const char* kSessionStop = "session.stop";
inline constexpr const char* kSessionEStop = "session.estop";
inline constexpr const char* kSessionAbort = "session.abort";
inline constexpr const char* kSessionEnd = "session.end";
inline constexpr const char* kSessionNote = "session.note";
inline constexpr const char* kWeightsSaved = "weights.saved";
inline constexpr const char* kWeightsReused = "weights.reused";
inline constexpr const char* kExportPdf = "export.pdf";
inline constexpr const char* kExportCsv = "export.csv";
inline constexpr const char* kExportJson = "export.json";
inline constexpr const char* kRescueImport = "rescue.import";
inline constexpr const char* kAccountCreate = "account.create";
inline constexpr const char* kAccountDisable = "account.disable";
inline constexpr const char* kAccountPassword = "account.password";
inline constexpr const char* kConfigChange = "config.change";
inline constexpr const char* kDeviceCommission = "device.commission";
// A station's file copied into a clinic server (db/database_copy.h); its changes say how
// many rows and what the file's own chain verified to.
inline constexpr const char* kDatabaseCopy = "database.copy";

}  // namespace exo::db::audit_action

namespace exo::db::audit_object {

inline constexpr const char* kAccount = "account";
inline constexpr const char* kSubject = "subject";
inline constexpr const char* kExercise = "exercise";
inline constexpr const char* kSession = "session";
inline constexpr const char* kWeights = "weights";
inline constexpr const char* kConfig = "config";
inline constexpr const char* kReport = "report";
inline constexpr const char* kDevice = "device";
inline constexpr const char* kDatabase = "database";

}  // namespace exo::db::audit_object
