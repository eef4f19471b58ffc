#pragma once
// Schema version 9 (after issue 21): why a joint could not be fitted, as a code with its two
// figures (db/impedance_reason.h) beside the English text of schema 8. Rows of schema 8 that were
// not fitted keep their text and get the code TextOnly, so that they are still shown, in their
// stored words.
#include "db/connection.h"

namespace exo::db {

void addNotFittedReasonCode(Connection& connection);

}  // namespace exo::db
