#pragma once
// Why a recorded session's joint impedance was not estimated at its end (services/impedance),
// as a code (the GUI's result card words it) with the one English text the CLI prints.
#include <string>

namespace exo::services {

enum class NotEstimatedCode {
    None,          // estimated (and stored)
    FileMoved,     // the database file was removed or replaced while the session ran
    NotCompleted,  // an ordinary session that did not complete: only completed ones are fitted
    StoreFailed,   // the fit could not be stored (detail: the database's error)
};

struct ImpedanceNotEstimated {
    NotEstimatedCode code = NotEstimatedCode::None;
    std::string detail;  // StoreFailed: the error, in English

    bool any() const { return code != NotEstimatedCode::None; }
};

// "only completed sessions are fitted", ...; empty for None.
std::string notEstimatedText(const ImpedanceNotEstimated& why);

}  // namespace exo::services
