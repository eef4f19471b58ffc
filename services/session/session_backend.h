#pragma once
// The hardware a session runs against, chosen by --backend, and the fault injections
// of --inject NAME@SECONDS resolved against it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/hardware/exo_hardware.h"
#include "core/hardware/fault_injector.h"
#include "core/runtime/session_loop.h"
#include "hal/hardware_backend.h"
#include "services/session/run_request.h"

namespace exo::services {

using SessionBackend = hal::HardwareBackend;

// sim, can-emulated or can:IFACE, for every session alike; the hardware runs at the one
// control period, run.config.period.
// drives_path: a drive config instead of the plant's defaults; record_frames: keep every
// CAN frame for --can-log (CAN backends only). Throws std::invalid_argument for an
// unknown backend, std::runtime_error when the transport cannot be opened.
// power_on_posture: can-emulated, where the arm is when the emulated drives power up (rad;
// none: the paper's rest posture); without_subject: the emulated bench powers up with nobody
// in it (to be commissioned first; attach_subject straps the run's subject in).
SessionBackend makeSessionBackend(const std::string& name, const ResolvedRun& run,
                                  std::uint64_t seed, const std::string& drives_path = "",
                                  bool record_frames = false,
                                  const std::optional<Vec2>& power_on_posture = std::nullopt,
                                  bool without_subject = false);

// The drives' config a CAN backend uses: the plant's, or `drives_path` over it.
hal::DriveConfig sessionDriveConfig(const ResolvedRun& run, const std::string& drives_path);

// The drives stop by themselves when the master falls silent for their heartbeat timeout; the
// application's own limit must come first. Throws std::invalid_argument naming both keys when
// safety.max_control_gap is not below master_heartbeat_timeout_ms minus one master heartbeat
// period (CAN backends only; `sim` has no drives).
void requireGapBelowDriveTimeout(const SafetyLimits& safety, const std::string& backend,
                                 const hal::DriveConfig& drives);

// A real CAN interface drives motors: only ever paced and supervised. Throws with the
// reason and the command to use when `backend` is can:IFACE and the session is not paced.
void requirePacedForRealHardware(const std::string& backend, bool realtime,
                                 const std::string& command);

// "stop@20" (the therapist's Stop at 20 s of the exercise's clock tau), "estop@2.5", "nan@3",
// "stall:30@5" (the real-time thread held 30 ms; paced sessions only), or a backend fault name;
// negative times fall on the approach. Throws with the accepted forms.
InjectionPlan parseInjections(const std::vector<std::string>& texts, FaultInjector* injector,
                              bool realtime);

}  // namespace exo::services
