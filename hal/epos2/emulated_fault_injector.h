#pragma once
// The emulated drives' faults behind the runtime's FaultInjector: "NAME" acts on the
// shoulder drive, "NAME:elbow" (or ":shoulder") picks the drive; bus-off acts on the bus.
#include <string_view>

#include "core/hardware/fault_injector.h"
#include "hal/epos2/emulated_drives.h"

namespace exo::hal {

class EmulatedFaultInjector final : public FaultInjector {
  public:
    explicit EmulatedFaultInjector(EmulatedDrives& drives) : drives_(drives) {}

    int faultId(std::string_view name) const noexcept override {
        int joint = 0;
        if (const auto colon = name.find(':'); colon != std::string_view::npos) {
            const std::string_view which = name.substr(colon + 1);
            joint = which == "shoulder" ? 0 : which == "elbow" ? 1 : -1;
            name = name.substr(0, colon);
        }
        const auto fault = parseFaultName(name);
        if (!fault || joint < 0) return -1;
        return static_cast<int>(*fault) * kJoints + joint;
    }
    void inject(int fault_id) noexcept override {
        if (fault_id < 0 || fault_id >= kEmulatedFaultCount * kJoints) return;
        drives_.inject(static_cast<EmulatedFault>(fault_id / kJoints), fault_id % kJoints);
    }

  private:
    EmulatedDrives& drives_;
};

}  // namespace exo::hal
