#pragma once
#include <CLI/CLI.hpp>

namespace exo::cli {

// Each registers its subcommand; the callback runs it and throws on failure.
void addSimulateCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
// The seed-001 gain conditions (4) and (7) of the Berghuis controller.
void addCheckGainsCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addTimingBaselineCommand(CLI::App& app);
// Two emulated EPOS2 drives and the plant on SocketCAN, as a separate process.
void addDriveEmulatorCommand(CLI::App& app);
// The database: db init; subject ...; exercise ...; session run|list|show|export.
void addDbCommand(CLI::App& app);
void addSubjectCommand(CLI::App& app);
void addExerciseCommand(CLI::App& app);
void addSessionCommand(CLI::App& app);
// The passive stretch assessment on a simulated subject, and its impedance estimate.
void addAssessCommand(CLI::App& app);
// The PDF reports (ui/report): report --session N | --subject CODE --pdf FILE.
void addReportCommand(CLI::App& app);
// Local accounts (user add|list|disable|passwd) and the audit trail (audit verify|list).
void addUserCommand(CLI::App& app);
void addAuditCommand(CLI::App& app);
// The station's device: `device home` (commissioning, no patient attached) and `device show`.
void addDeviceCommand(CLI::App& app);

}  // namespace exo::cli
