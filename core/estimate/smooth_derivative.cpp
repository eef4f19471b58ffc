#include "core/estimate/smooth_derivative.h"

#include <stdexcept>

#include <fmt/format.h>

namespace exo {

SmoothDerivative::SmoothDerivative(int half_window, double dt) : m_(half_window) {
    if (half_window < 2 || half_window > 500 || !(dt > 0.0)) {
        throw std::invalid_argument(fmt::format(
            "smoothing filter: the half window must be 2 to 500 samples and the step positive "
            "(got {} samples, {} s)",
            half_window, dt));
    }
    const int n = 2 * m_ + 1;
    for (auto& w : weights_) w.assign(static_cast<std::size_t>(n), 0.0);
    // k(x) = (1 - x^2)^4 with x = s / (m dt): zero at both ends of the window.
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = static_cast<double>(i - m_) / static_cast<double>(m_);
        const double a = 1.0 - x * x;
        weights_[0][i] = a * a * a * a;
        sum += weights_[0][i];
    }
    for (double& w : weights_[0]) w /= sum;
    // The derivatives are the smoothing of the central differences (f(t+1) - f(t-1)) / 2dt and
    // (f(t+1) - 2 f(t) + f(t-1)) / dt^2: exactly, so that the smoothed second difference of q
    // matches the smoothed torque of a zero-order hold, (u_k-1 + u_k) / 2, term for term.
    const auto w0 = [&](int i) { return i >= 0 && i < n ? weights_[0][i] : 0.0; };
    for (int i = 0; i < n; ++i) {
        weights_[1][i] = (w0(i + 1) - w0(i - 1)) / (2.0 * dt);
        weights_[2][i] = (w0(i + 1) - 2.0 * w0(i) + w0(i - 1)) / (dt * dt);
    }
}

double SmoothDerivative::at(std::span<const double> x, std::size_t i,
                            int derivative) const noexcept {
    // sum over s of w(s) x(t - s): the sample at offset s from the centre weighs w(-s).
    const auto& w = weights_[derivative];
    const std::size_t m = static_cast<std::size_t>(m_);
    double sum = 0.0;
    for (std::size_t k = 0; k < w.size(); ++k) sum += w[k] * x[i + m - k];
    return sum;
}

}  // namespace exo
