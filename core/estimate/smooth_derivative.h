#pragma once
// Smoothing and differentiation by one symmetric kernel k(t) = (1 - (t/T)^2)^4 on |t| <= T,
// the derivatives being the kernel's smoothing of q's central first and second differences:
// dq and ddq are exactly the differences of the smoothed q, with no phase lag. Because every signal
// of the dynamics is smoothed by the same kernel, M ddq + ... = u stays exact between the smoothed
// torque and the smoothed derivatives for every linear term. (A Savitzky-Golay filter's smoothing
// and derivative weights are not derivatives of one another: on the assessment's velocity ramps
// that mismatch biased the shoulder's fitted stiffness by 0.1 %, growing with the window.) Samples
// within m of either end get no value.
#include <span>
#include <vector>

namespace exo {

class SmoothDerivative {
  public:
    // m samples each side of the centre (T = m dt). Throws std::invalid_argument unless
    // 2 <= half_window <= 500 and dt > 0.
    SmoothDerivative(int half_window, double dt);

    int halfWindow() const noexcept { return m_; }
    // The smoothed value (derivative 0) or its first or second derivative at x[i], for
    // m <= i < size - m.
    double at(std::span<const double> x, std::size_t i, int derivative) const noexcept;
    // The 2m + 1 weights of a derivative, symmetric for 0 (as `at` applies them, reversed).
    const std::vector<double>& weights(int derivative) const noexcept {
        return weights_[derivative];
    }

  private:
    int m_;
    std::vector<double> weights_[3];  // 2m + 1 per derivative, dt included
};

}  // namespace exo
