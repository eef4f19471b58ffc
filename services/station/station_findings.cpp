#include "services/station/station_findings.h"

#include <array>
#include <utility>

#include <fmt/format.h>

#include "core/math/types.h"

namespace exo::services {
namespace {

constexpr std::array<std::pair<StationFinding, const char*>, 11> kCodes{{
    {StationFinding::LongGap, "long_gap"},
    {StationFinding::Stall, "stall"},
    {StationFinding::NoRealtime, "no_realtime"},
    {StationFinding::MemoryNotLocked, "memory_not_locked"},
    {StationFinding::CanMissing, "can_missing"},
    {StationFinding::CanNotCan, "can_not_can"},
    {StationFinding::CanDown, "can_down"},
    {StationFinding::CanErrorState, "can_error_state"},
    {StationFinding::BitrateMismatch, "bitrate_mismatch"},
    {StationFinding::CanInUse, "can_in_use"},
    {StationFinding::DriveAbsent, "drive_absent"},
}};

const char* jointName(int joint) {
    return joint >= 0 && joint < kJoints ? kJointNames[joint] : "?";
}

}  // namespace

const char* findingCode(StationFinding code) {
    for (const auto& [c, name] : kCodes) {
        if (c == code) return name;
    }
    return "unknown";
}

std::string findingText(const Finding& f) {
    switch (f.code) {
        case StationFinding::LongGap:
            return fmt::format(
                "this station held its control loop for {:.0f} ms during the check, longer than "
                "the {:.0f} ms after which a session ends its exercise early "
                "(safety.max_control_gap): a session may end early. Close other programs and "
                "check the real-time set-up before the patient is strapped in",
                f.value * 1e3, f.limit * 1e3);
        case StationFinding::Stall:
            return fmt::format(
                "this station held its control loop for {:.0f} ms during the check (a session "
                "records a warning above {:.0f} ms, safety.stall_warning): sessions will go on, "
                "with stall warnings",
                f.value * 1e3, f.limit * 1e3);
        case StationFinding::NoRealtime:
            return "real-time scheduling is not in effect: " + f.text;
        case StationFinding::MemoryNotLocked:
            return "the control loop's memory is not locked: " + f.text;
        case StationFinding::CanMissing:
            return fmt::format("the CAN interface {} does not exist on this computer", f.text);
        case StationFinding::CanNotCan:
            return fmt::format("the network interface {} is not a CAN interface", f.text);
        case StationFinding::CanDown:
            return fmt::format(
                "the CAN interface {} is down: bring it up (sudo ip link set {} up type can "
                "bitrate {:.0f})",
                f.text, f.text, f.limit);
        case StationFinding::CanErrorState:
            return fmt::format(
                "the CAN controller reports the state {}: check the cabling and the terminations",
                f.text);
        case StationFinding::BitrateMismatch:
            return fmt::format(
                "the CAN interface runs at {:.0f} bit/s but drives.yaml says {:.0f} bit/s: set "
                "one to the other",
                f.value, f.limit);
        case StationFinding::CanInUse:
            return "the CAN interface is in use (" + f.text + "): the drives were not asked";
        case StationFinding::DriveAbsent:
            return fmt::format("the {} drive did not answer: {}", jointName(f.joint), f.text);
    }
    return f.text;
}

nlohmann::json findingsToJson(const std::vector<Finding>& findings) {
    nlohmann::json out = nlohmann::json::array();
    for (const Finding& f : findings) {
        nlohmann::json j{{"code", findingCode(f.code)},
                         {"value", f.value},
                         {"limit", f.limit},
                         {"detail", f.text},
                         {"text", findingText(f)}};
        j["joint"] = f.joint >= 0 ? nlohmann::json(jointName(f.joint)) : nlohmann::json(nullptr);
        out.push_back(std::move(j));
    }
    return out;
}

std::vector<Finding> findingsFromJson(const nlohmann::json& j) {
    std::vector<Finding> out;
    if (!j.is_array()) return out;
    for (const nlohmann::json& e : j) {
        const std::string code = e.value("code", "");
        Finding f;
        bool known = false;
        for (const auto& [c, name] : kCodes) {
            if (code == name) {
                f.code = c;
                known = true;
            }
        }
        if (!known) continue;
        f.value = e.value("value", 0.0);
        f.limit = e.value("limit", 0.0);
        f.text = e.value("detail", "");
        if (e.contains("joint") && e["joint"].is_string()) {
            for (int k = 0; k < kJoints; ++k) {
                if (e["joint"].get<std::string>() == kJointNames[k]) f.joint = k;
            }
        }
        out.push_back(std::move(f));
    }
    return out;
}

}  // namespace exo::services
