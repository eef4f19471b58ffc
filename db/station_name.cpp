#include "db/station_name.h"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <stdexcept>

namespace exo::db {
namespace {

std::string& setName() {
    static std::string name;  // written once at the start, before the threads
    return name;
}

}  // namespace

std::string stationName() {
    if (!setName().empty()) return setName();
    if (const char* name = std::getenv("EXOREHAB_STATION"); name != nullptr && *name != '\0') {
        return name;
    }
    std::array<char, 256> host{};
    if (gethostname(host.data(), host.size() - 1) == 0 && host[0] != '\0') return host.data();
    return "station";
}

std::string stationNameProblem(const std::string& name) {
    bool control = false;
    for (const char c : name) control = control || static_cast<unsigned char>(c) < 0x20;
    if (!name.empty() && name.size() <= 64 && !control) return {};
    return "a station's name is 1 to 64 characters without control characters, e.g. room-2 "
           "(got '" +
           name + "')";
}

void setStationName(const std::string& name) {
    if (const std::string problem = stationNameProblem(name); !problem.empty())
        throw std::invalid_argument(problem);
    setName() = name;
}

}  // namespace exo::db
