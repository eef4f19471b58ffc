#pragma once
// The GUI's emulated CAN bench (can-emulated): powered up at its first use and held as long as
// the application runs, as a real station's drives stay powered between sessions. The Device
// page homes it once; every session after runs on the same drives, still homed. (The command
// line's bench powers up with each command instead: its sessions take --home.)
// Used from the GUI thread only; the backend it hands out is driven by one job at a time (a
// homing or a session, never both: the pages refuse the one while the other runs).
#include <memory>

#include "hal/hardware_backend.h"

namespace exo::services {

class EmulatedBench {
  public:
    // The bench, its drives powered up at the first call (encoders at 0, not homed, nobody in
    // it, the arm at the paper's rest posture); the same bench at every call after.
    std::shared_ptr<hal::HardwareBackend> backend();
    bool poweredUp() const { return backend_ != nullptr; }

    // Whether its last homing succeeded since it powered up (the drives' own referenced bit
    // still decides at each session's start).
    bool homed() const { return homed_; }
    void setHomed(bool homed) { homed_ = homed; }

  private:
    std::shared_ptr<hal::HardwareBackend> backend_;
    bool homed_ = false;
};

}  // namespace exo::services
