#include "db/station_name.h"

#include <unistd.h>

#include <array>
#include <cstdlib>

namespace exo::db {

std::string stationName() {
    if (const char* name = std::getenv("EXOREHAB_STATION"); name != nullptr && *name != '\0') {
        return name;
    }
    std::array<char, 256> host{};
    if (gethostname(host.data(), host.size() - 1) == 0 && host[0] != '\0') return host.data();
    return "station";
}

}  // namespace exo::db
