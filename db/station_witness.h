#pragma once
// A station's own witness of a clinic server's audit chain (issue 28): after each of its
// transactions that appended audit rows commits, the station writes the chain's head as it
// then is into a file of its own (the last head replaces the one before: it covers every row
// before it, since each row's hash covers its predecessor's). Whoever owns the server can
// recompute the chain; they cannot change this file on every station. `audit verify` on a
// server checks it (and `--against FILE` takes it like any other witness).
#include <optional>
#include <string>

#include "db/connection.h"

namespace exo::db {

// appDataDir()/audit-heads/HOST_PORT_DATABASE.txt for this server database; none on a file.
std::optional<std::string> stationWitnessPath(Connection& c);

// Writes "TIME STATION audit head: row N, sha256 HASH" into stationWitnessPath(), replacing
// the file atomically. Never throws (the action has committed): returns why not, if it could
// not, else an empty string. On a file: nothing.
std::string keepStationWitness(Connection& c);

}  // namespace exo::db
