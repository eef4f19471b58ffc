#include "services/device/device_homing.h"

#include <stdexcept>

#include <fmt/format.h>

#include "services/session/session_backend.h"

namespace exo::services {

ResolvedRun deviceRun(const std::string& config_path) {
    RunRequest request;
    request.subject = "exo";  // nobody in the device
    request.config_path = config_path;
    return resolveRun(request);
}

void requireDriveBackend(const std::string& backend) {
    if (backend == "can-emulated" || (backend.rfind("can:", 0) == 0 && backend.size() > 4)) return;
    throw std::invalid_argument(fmt::format(
        "--backend {}: the device's drives are on CAN: --backend can:IFACE (e.g. can:can0), or "
        "can-emulated for the emulated bench",
        backend));
}

CommissioningRecord homeDevice(const HomingRequest& request, CommandMailbox& commands) {
    requireDriveBackend(request.backend);
    if (request.power_on_posture && request.backend != "can-emulated")
        throw std::invalid_argument("--power-on-posture: for the emulated bench only");
    const ResolvedRun run = deviceRun(request.config_path);
    std::shared_ptr<hal::HardwareBackend> backend = request.held;
    if (!backend) {
        backend = std::make_shared<hal::HardwareBackend>(
            makeSessionBackend(request.backend, run, run.seed, request.drives_path, false,
                               request.power_on_posture, true));
    } else if (backend->attach_subject) {
        // The user confirmed it: whoever was in the held bench's last session is out.
        backend->attach_subject(run.plant.subject);
    }
    CommissioningOptions options;
    options.joint = request.joint;
    options.realtime = request.paced || request.backend != "can-emulated";  // real: always paced
    return commissionDevice(*backend, run, options, commands);
}

}  // namespace exo::services
