#pragma once
// Faults a backend can inject on request (the EPOS2 emulator: heartbeat-loss,
// emcy-overcurrent, ...). Names are resolved before the session starts; inject() runs
// on the real-time thread.
#include <string_view>

namespace exo {

class FaultInjector {
  public:
    virtual ~FaultInjector() = default;
    // The id of a named fault, or -1 when this backend does not know it.
    virtual int faultId(std::string_view name) const noexcept = 0;
    virtual void inject(int fault_id) noexcept = 0;
};

}  // namespace exo
