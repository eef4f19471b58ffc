#pragma once
// The hardware a session runs against, chosen by --backend, and the fault injections
// of --inject NAME@SECONDS resolved against it.
#include <memory>
#include <string>
#include <vector>

#include "app/cli/run_options.h"
#include "core/hardware/exo_hardware.h"
#include "core/hardware/fault_injector.h"
#include "core/runtime/session_loop.h"
#include "hal/hardware_backend.h"

namespace exo::cli {

using SessionBackend = hal::HardwareBackend;

// sim, can-emulated or can:IFACE, for `simulate`, `run` and `session run` alike.
// drives_path: a drive config instead of the plant's defaults; record_frames: keep every
// CAN frame for --can-log (CAN backends only). Throws std::invalid_argument for an
// unknown backend, std::runtime_error when the transport cannot be opened.
SessionBackend makeSessionBackend(const std::string& name, const ResolvedRun& run,
                                  std::uint64_t seed, const std::string& drives_path = "",
                                  bool record_frames = false);

// "estop@2.5", "nan@3", or a backend fault name; throws with the accepted forms.
InjectionPlan parseInjections(const std::vector<std::string>& texts, FaultInjector* injector);

}  // namespace exo::cli
