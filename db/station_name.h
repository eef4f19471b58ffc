#pragma once
// The name this station goes by in its commissioning records (and, with a clinic server, its
// sessions and audit rows): $EXOREHAB_STATION when set, else the host's name.
#include <string>

namespace exo::db {

std::string stationName();

}  // namespace exo::db
