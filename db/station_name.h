#pragma once
// The name this station goes by in its commissioning records (and, with a clinic server, its
// sessions, its locks and its audit rows): the setting `station.name` when the application
// set one (the GUI's --station, remembered), else $EXOREHAB_STATION, else the host's name.
#include <string>

namespace exo::db {

std::string stationName();

// Empty when `name` can name a station; else what is wrong and what a name may be (1 to 64
// characters, no control character).
std::string stationNameProblem(const std::string& name);
// Sets the name for this process, before any thread uses it (the GUI at its start). Throws
// std::invalid_argument with stationNameProblem's text for a name it refuses.
void setStationName(const std::string& name);

}  // namespace exo::db
