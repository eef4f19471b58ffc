#include "core/exercise/quintic_move.h"

#include <algorithm>
#include <cmath>

namespace exo {

// With u = t / T and zero velocity and acceleration at u = 0, the quintic through
// q(1) = q0 + d, q'(1) = V, q''(1) = A (derivatives in u: V = T dq, A = T^2 ddq) is
//   q(u) = q0 + d h(u) + V g(u) + A k(u),
//   h = u^3 (10 - 15u + 6u^2), g = -4u^3 + 7u^4 - 3u^5, k = u^3 / 2 - u^4 + u^5 / 2.
// With V = A = 0 it is the classic rest-to-rest quintic, evaluated the same way.
QuinticMove::QuinticMove(const Vec2& from, const DesiredState& to, double duration) noexcept
    : from_(from),
      delta_(to.q - from),
      end_dq_(to.dq * duration),
      end_ddq_(to.ddq * (duration * duration)),
      duration_(duration) {}

DesiredState QuinticMove::at(double elapsed) const noexcept {
    const double T = duration_;
    DesiredState d;
    if (T <= 0.0) {
        d.q = from_ + delta_;
        return d;
    }
    const double u = std::clamp(elapsed / T, 0.0, 1.0);
    const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
    const double h = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    const double dh = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
    const double ddh = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
    d.q = from_ + h * delta_;
    d.dq = dh * delta_;
    d.ddq = ddh * delta_;
    if (!end_dq_.isZero() || !end_ddq_.isZero()) {
        const double g = -4.0 * u3 + 7.0 * u4 - 3.0 * u5;
        const double dg = (-12.0 * u2 + 28.0 * u3 - 15.0 * u4) / T;
        const double ddg = (-24.0 * u + 84.0 * u2 - 60.0 * u3) / (T * T);
        const double k = 0.5 * u3 - u4 + 0.5 * u5;
        const double dk = (1.5 * u2 - 4.0 * u3 + 2.5 * u4) / T;
        const double ddk = (3.0 * u - 12.0 * u2 + 10.0 * u3) / (T * T);
        d.q += g * end_dq_ + k * end_ddq_;
        d.dq += dg * end_dq_ + dk * end_ddq_;
        d.ddq += ddg * end_dq_ + ddk * end_ddq_;
    }
    return d;
}

double QuinticMove::peakSpeed(double step) const noexcept {
    double peak = 0.0;
    const long n = duration_ > 0.0 ? static_cast<long>(std::ceil(duration_ / step)) : 0;
    for (long i = 0; i <= n; ++i) {
        peak = std::max(peak, at(static_cast<double>(i) * step).dq.cwiseAbs().maxCoeff());
    }
    return peak;
}

QuinticMove planQuinticMove(const Vec2& from, const DesiredState& to, double peak_speed,
                            double min_time, double period) {
    const double allowed = std::max(peak_speed, to.dq.cwiseAbs().maxCoeff());
    const double distance = (to.q - from).cwiseAbs().maxCoeff();
    // A rest-to-rest quintic peaks at 1.875 distance / T: a first guess, then lengthened
    // until the sampled peak (the end velocity changes it) is within the limit.
    double T = std::max(min_time, 1.875 * distance / allowed);
    const auto whole = [period](double t) { return std::ceil(t / period - 1e-9) * period; };
    T = whole(T);
    const double step = std::max(period, T / 2000.0);
    for (int i = 0; i < 60; ++i) {
        const QuinticMove move(from, to, T);
        if (move.peakSpeed(step) <= allowed * (1.0 + 1e-9)) return move;
        T = whole(T * 1.05);
    }
    return QuinticMove(from, to, T);
}

}  // namespace exo
