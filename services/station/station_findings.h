#pragma once
// What the station check found that a therapist should know before the patient is strapped
// in, as data (a code and its figures), so that the CLI says it in English here and the GUI
// in the user's language. A finding never refuses a session: the station may still start.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace exo::services {

enum class StationFinding {
    LongGap,          // value: the longest gap, s; limit: safety.max_control_gap
    Stall,            // value: the longest gap, s; limit: safety.stall_warning
    NoRealtime,       // text: what to do (RealtimeAdvice, in English)
    MemoryNotLocked,  // value: bytes locked; text: why not
    CanMissing,       // the interface does not exist
    CanNotCan,        // it exists but is no CAN interface
    CanDown,          // it is down
    CanErrorState,    // text: the controller's state (error-passive, bus-off, ...)
    BitrateMismatch,  // value: the interface's bit/s; limit: drives.yaml's
    CanInUse,         // text: who holds it
    DriveAbsent,      // joint: which; text: why (no answer to the SDO read of 0x1018)
};

struct Finding {
    StationFinding code = StationFinding::Stall;
    double value = 0.0;
    double limit = 0.0;
    int joint = -1;
    std::string text;  // the detail the code does not carry (English, from the layer below)
};

const char* findingCode(StationFinding code);
// The finding in plain English, with its figures.
std::string findingText(const Finding& f);

nlohmann::json findingsToJson(const std::vector<Finding>& findings);
// From a stored check; entries of a code this build does not know are skipped.
std::vector<Finding> findingsFromJson(const nlohmann::json& j);

}  // namespace exo::services
