#include "app/cli/impedance_print.h"

#include <string>

#include <fmt/format.h>

namespace exo::cli {
namespace {

constexpr double kDegree = 0.017453292519943295;  // rad

std::string figure(const db::StoredFigure& f, int decimals, double scale = 1.0) {
    return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", f.value * scale, decimals, f.ci_low * scale,
                       decimals, f.ci_high * scale, decimals);
}

const char* endWords(StretchEnd e) {
    return e == StretchEnd::EndFeel      ? "end-feel"
           : e == StretchEnd::DriveLimit ? "drive near its limit"
                                         : "edge of the allowed range";
}

void printRange(const db::StoredJointImpedance& f, int j) {
    if (!f.range) return;
    const db::StoredRange& r = *f.range;
    fmt::print("  {}: range at {:.1f} N m: {:.1f} deg ({}) to {:.1f} deg ({}), {:.1f} deg\n",
               kJointNames[j], r.end_feel_torque, r.low.angle / kDegree, endWords(r.low.ended_by),
               r.high.angle / kDegree, endWords(r.high.ended_by), r.range() / kDegree);
}

}  // namespace

void printImpedance(const db::StoredImpedance& imp) {
    for (int j = 0; j < kJoints; ++j) {
        const db::StoredJointImpedance& f = imp.joints[static_cast<std::size_t>(j)];
        printRange(f, j);
        if (!f.fitted) {
            fmt::print("  {}: not fitted: {}\n", kJointNames[j], f.why_not);
            continue;
        }
        fmt::print(
            "  {}: stiffness {} N m/rad ({} N m/deg), damping {} N m s/rad, rest angle {} rad, "
            "reflex gain {} N m s/rad, threshold {} rad/s; R2 {:.3f}, {} samples",
            kJointNames[j], figure(f.stiffness, 3), figure(f.stiffness, 4, kDegree),
            figure(f.damping, 3), figure(f.rest_angle, 3), figure(f.reflex_gain, 3),
            figure(f.reflex_threshold, 3), f.r2, f.samples);
        if (f.catch_angle) fmt::print(", catch angle {:.3f} rad", *f.catch_angle);
        fmt::print("{}\n", f.single_speed_band
                               ? " (one speed band: an ordinary session, wider intervals)"
                               : "");
    }
}

void printSessionImpedance(const services::RecordedReport& r) {
    if (!r.impedance) {
        fmt::print("  joint impedance not estimated: {}\n",
                   services::notEstimatedText(r.impedance_not_estimated));
        return;
    }
    fmt::print("  joint impedance (95 % intervals), stored with the session:\n");
    printImpedance(*r.impedance);
}

}  // namespace exo::cli
