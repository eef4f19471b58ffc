#include "services/impedance/not_fitted_text.h"

#include <fmt/format.h>

#include "core/math/types.h"

namespace exo::services {

std::string notFittedText(const db::NotFittedReason& r) {
    const char* name = r.joint >= 0 && r.joint < kJoints ? kJointNames[r.joint] : "joint";
    switch (r.code) {
        case db::NotFittedCode::None:
        case db::NotFittedCode::TextOnly:
            return {};
        case db::NotFittedCode::NoSamples:
            return fmt::format("no samples of the {} while the session ran", name);
        case db::NotFittedCode::TooSlow:
            return fmt::format(
                "too slow: the {} never moved faster than {:.3f} rad/s (a fit needs more than "
                "{} rad/s)",
                name, r.measured, r.needed);
        case db::NotFittedCode::TooShort:
            return fmt::format(
                "too short: the {} moved for {:.1f} s (a fit needs at least {} s of motion)", name,
                r.measured, r.needed);
        case db::NotFittedCode::TooSmallRange:
            return fmt::format(
                "too small a range: the {} moved through {:.3f} rad (a fit needs at least {} "
                "rad)",
                name, r.measured, r.needed);
        case db::NotFittedCode::NoResult:
            return "the fit gave no result";
        case db::NotFittedCode::EstimateFailed:
            return "the estimate failed";
        case db::NotFittedCode::TooStiff:
            return fmt::format(
                "too stiff to stretch far enough: the {} reached {:.3f} rad of range, where it "
                "resisted with {:.1f} N m (a fit needs at least {} rad)",
                name, r.measured, r.torque, r.needed);
    }
    return {};
}

}  // namespace exo::services
