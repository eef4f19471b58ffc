#pragma once
// Why a joint's impedance could not be fitted, as a code with its figures, so that each layer
// words it in its own language (as db::EndCause does for a session's end): the
// estimator gives it (services/estimate), the database keeps it beside its English text
// (db/impedance_repository.h), the CLI and the JSON print the English text
// (services/impedance/not_fitted_text.h), the GUI and the PDF word the code
// (ui/report/impedance_text.h). Stored as integers: never renumber.
#include <string_view>

namespace exo::db {

enum class NotFittedCode : int {
    None = 0,            // fitted
    TextOnly = 1,        // stored before schema 9: only its English words (why_not) are known
    NoSamples = 2,       // no sample of the joint while the session ran
    TooSlow = 3,         // measured: the joint's peak speed; needed: the speed a fit needs (rad/s)
    TooShort = 4,        // measured: s of motion above that speed; needed: the s a fit needs
    TooSmallRange = 5,   // measured: the range travelled; needed: the range a fit needs (rad)
    NoResult = 6,        // the fit gave no result
    EstimateFailed = 7,  // the estimate itself failed (why_not holds the error)
    // Schema 12: the assessment's stretches met the patient's end-feel before the joint moved
    // far or long enough. measured: the range reached; needed: the range a fit needs (rad);
    // torque: the resistance where it stopped (N m).
    TooStiff = 8,
};

inline constexpr int kLastNotFittedCode = static_cast<int>(NotFittedCode::TooStiff);

struct NotFittedReason {
    NotFittedCode code = NotFittedCode::None;
    int joint = 0;          // 0 shoulder, 1 elbow
    double measured = 0.0;  // what the joint's data showed (the code says its unit)
    double needed = 0.0;    // what a fit needs
    double torque = 0.0;    // N m, TooStiff's
};

// Whether `measured` and `needed` mean something for this code.
constexpr bool hasFigures(NotFittedCode c) {
    return c == NotFittedCode::TooSlow || c == NotFittedCode::TooShort ||
           c == NotFittedCode::TooSmallRange || c == NotFittedCode::TooStiff;
}

// A stable lower-case key for scripts (the JSON's why_not_code): "too_slow", ...
constexpr std::string_view toKey(NotFittedCode c) {
    switch (c) {
        case NotFittedCode::None:
            return "none";
        case NotFittedCode::TextOnly:
            return "text_only";
        case NotFittedCode::NoSamples:
            return "no_samples";
        case NotFittedCode::TooSlow:
            return "too_slow";
        case NotFittedCode::TooShort:
            return "too_short";
        case NotFittedCode::TooSmallRange:
            return "too_small_range";
        case NotFittedCode::NoResult:
            return "no_result";
        case NotFittedCode::EstimateFailed:
            return "estimate_failed";
        case NotFittedCode::TooStiff:
            return "too_stiff";
    }
    return "text_only";
}

}  // namespace exo::db
