#include "services/station/can_station_check.h"

#include <exception>
#include <memory>

#include <fmt/format.h>

#include "hal/can_exo.h"
#include "hal/canopen/sdo_client.h"
#include "hal/epos2/epos2_setup.h"
#include "services/session/session_backend.h"

namespace exo::services {
namespace {

ResolvedRun deviceRun() {
    RunRequest request;
    request.subject = "exo";  // nobody in the device
    return resolveRun(request);
}

// The interface as the kernel reports it; false when the drives cannot be asked on it.
bool checkLink(const std::string& iface, const hal::DriveConfig& drives, CanCheck& c,
               std::vector<Finding>& findings) {
    c.link = hal::readCanLink(iface);
    const hal::CanLinkInfo& l = *c.link;
    if (!l.exists) {
        findings.push_back({StationFinding::CanMissing, 0.0, 0.0, -1, iface});
        return false;
    }
    if (!l.is_can) {
        findings.push_back({StationFinding::CanNotCan, 0.0, 0.0, -1, iface});
        return false;
    }
    if (!l.up) {
        findings.push_back(
            {StationFinding::CanDown, 0.0, static_cast<double>(drives.bitrate), -1, iface});
        return false;
    }
    if (l.can_state && *l.can_state != "error-active") {
        findings.push_back({StationFinding::CanErrorState, 0.0, 0.0, -1, *l.can_state});
    }
    if (l.bitrate && drives.bitrate > 0 &&
        static_cast<std::int64_t>(*l.bitrate) != static_cast<std::int64_t>(drives.bitrate)) {
        findings.push_back({StationFinding::BitrateMismatch,
                            static_cast<double>(*l.bitrate),
                            static_cast<double>(drives.bitrate),
                            -1,
                            {}});
    }
    return true;
}

// Each drive's identity (0x1018) by SDO: present when it answers.
void askDrives(hal::CanExo& can, CanCheck& c, std::vector<Finding>& findings) {
    for (int j = 0; j < kJoints; ++j) {
        DrivePresence& d = c.drives[j];
        d.joint = j;
        d.node = can.config().joints[j].node_id;
        try {
            hal::canopen::SdoClient sdo(can.bus(), d.node, 0.2);
            const hal::epos2::DriveIdentity id = hal::epos2::readIdentity(sdo);
            d.present = true;
            d.serial_number = id.serial_number;
            d.vendor_id = id.vendor_id;
            d.product_code = id.product_code;
        } catch (const std::exception& e) {
            d.error = fmt::format("node {}: {}", d.node, e.what());
            findings.push_back({StationFinding::DriveAbsent, 0.0, 0.0, j, d.error});
        }
    }
}

}  // namespace

CanCheck checkCan(const std::string& backend_name, const std::string& drives_path,
                  hal::HardwareBackend* backend, std::vector<Finding>& findings) {
    CanCheck c;
    c.backend = backend_name;
    c.emulated = backend_name == "can-emulated";
    const ResolvedRun run = deviceRun();
    const hal::DriveConfig drives = sessionDriveConfig(run, drives_path);
    c.configured_bitrate = drives.bitrate;
    for (int j = 0; j < kJoints; ++j) {
        c.drives[j].joint = j;
        c.drives[j].node = drives.joints[j].node_id;
    }
    if (!c.emulated && !checkLink(backend_name.substr(4), drives, c, findings)) return c;
    std::unique_ptr<hal::HardwareBackend> own;
    if (backend == nullptr) {
        try {
            // Takes the interface's lock: a session holding it is named, not disturbed.
            own = std::make_unique<hal::HardwareBackend>(makeSessionBackend(
                backend_name, run, run.seed, drives_path, false, std::nullopt, true));
        } catch (const std::exception& e) {
            c.in_use = e.what();
            findings.push_back({StationFinding::CanInUse, 0.0, 0.0, -1, c.in_use});
            return c;
        }
        backend = own.get();
    }
    if (backend->can != nullptr) askDrives(*backend->can, c, findings);
    return c;
}

nlohmann::json CanCheck::toJson() const {
    nlohmann::json j;
    j["backend"] = backend;
    j["emulated"] = emulated;
    if (link) {
        const hal::CanLinkInfo& l = *link;
        j["interface"] = {{"name", l.name},  {"exists", l.exists},       {"is_can", l.is_can},
                          {"up", l.up},      {"operstate", l.operstate}, {"kind", l.kind},
                          {"error", l.error}};
        j["interface"]["bitrate"] = l.bitrate ? nlohmann::json(*l.bitrate) : nlohmann::json();
        j["interface"]["state"] = l.can_state ? nlohmann::json(*l.can_state) : nlohmann::json();
    } else {
        j["interface"] = nullptr;
    }
    // The emulated wire runs at drives.yaml's bitrate; a real interface reports its own.
    j["bitrate"] = emulated                ? nlohmann::json(configured_bitrate)
                   : link && link->bitrate ? nlohmann::json(*link->bitrate)
                                           : nlohmann::json();
    j["configured_bitrate"] = configured_bitrate;
    j["in_use"] = in_use.empty() ? nlohmann::json() : nlohmann::json(in_use);
    nlohmann::json list = nlohmann::json::array();
    for (const DrivePresence& d : drives) {
        list.push_back({{"joint", kJointNames[d.joint]},
                        {"node", d.node},
                        {"present", d.present},
                        {"serial_number", d.serial_number},
                        {"vendor_id", d.vendor_id},
                        {"product_code", d.product_code},
                        {"error", d.error.empty() ? nlohmann::json() : nlohmann::json(d.error)}});
    }
    j["drives"] = list;
    return j;
}

}  // namespace exo::services
