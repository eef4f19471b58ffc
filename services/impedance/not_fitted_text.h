#pragma once
// The English words of why a joint could not be fitted (db::NotFittedReason), written once:
// the CLI, the JSON's "why_not" and the database's text column print them; the GUI and the PDF
// word the code themselves (ui/report/impedance_text.h).
#include <string>

#include "db/impedance_reason.h"

namespace exo::services {

// "too slow: the elbow never moved faster than 0.031 rad/s (a fit needs more than 0.05
// rad/s)". Empty for None; TextOnly has no words of its own (the stored text is them).
std::string notFittedText(const db::NotFittedReason& reason);

}  // namespace exo::services
