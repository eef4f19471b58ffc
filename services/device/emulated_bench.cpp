#include "services/device/emulated_bench.h"

#include "services/device/device_homing.h"
#include "services/session/session_backend.h"

namespace exo::services {

std::shared_ptr<hal::HardwareBackend> EmulatedBench::backend() {
    if (!backend_) {
        const ResolvedRun device = deviceRun();
        backend_ = std::make_shared<hal::HardwareBackend>(
            makeSessionBackend("can-emulated", device, device.seed, "", false, std::nullopt, true));
    }
    return backend_;
}

}  // namespace exo::services
