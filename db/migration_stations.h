#pragma once
// Schema 14: several stations on one clinic server (issue 28). Each audit row and session
// names its station; each audit row says which clock timed it ('server': the server's, so
// that rows of several stations keep one order; 'station': the station's own, on a file or
// a rescue imported later) and which hash format it carries (1: the rows hashed before this
// version, which still verify; 2: the station and the clock are in the hash too). On a
// server the head of the chain moves by a SECURITY DEFINER trigger, so that the stations'
// role (db/pg_station_role.h) needs no UPDATE on it.
#include "db/connection.h"

namespace exo::db {

void addStations(Connection& c);
void addStationsPostgres(Connection& c);

}  // namespace exo::db
