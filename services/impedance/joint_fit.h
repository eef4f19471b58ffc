#pragma once
// One joint's least-squares impedance fit (impedance_estimate.h says the method): the columns,
// the threshold's 1-D search, the blocks' sandwich intervals.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "services/impedance/impedance_estimate.h"
#include "services/impedance/impedance_samples.h"

namespace exo::services {

// The five figures in the order of JointFit::value and ::sd.
enum FigureIndex { kFigStiffness, kFigDamping, kFigRestAngle, kFigReflexGain, kFigThreshold };
constexpr int kFigureCount = 5;

struct JointFit {
    JointImpedance figures;  // fitted = true; samples and single_speed_band left to the caller;
                             // the intervals from the noise alone (withSystematic widens them)
    std::array<double, kFigureCount> value{}, sd{};    // the estimate, its noise standard error
    double t = 0.0;                                    // Student's t of the intervals
    double threshold_low = 0.0, threshold_high = 0.0;  // the threshold's search range
    std::vector<double> fitted;                        // the model's torque at each row
    std::vector<double> reflex;  // its reflex part, R max(0, |dq| - v_th) sign(dq)
    double residual_rms = 0.0;   // N m
};

// `rows`: the joint's samples in time order; `gravity`: m/s^2; `block_s`: the intervals'
// block length; the threshold is searched from `min_threshold` (rad/s) to 0.9 of the peak speed.
// The caller has checked that the rows support a fit.
// `samples`: where the rows come from (their full-rate velocity and the kernel).
// `near`: a threshold already found (a refit's): only its neighbourhood, a grid step either
// side, is searched (the refits of the intervals' sensitivity analysis, impedance_estimate.cpp).
JointFit fitJoint(const ArmSamples& samples, const std::vector<ArmSample>& rows, int joint,
                  double gravity, double block_s, double min_threshold,
                  std::optional<double> near = std::nullopt);

// `fit`'s figures with each interval widened by a systematic error in quadrature,
// sd_total = sqrt(sd^2 + max_v (value_v - value)^2), the largest change of the figure over the
// `variants` (the same joint fitted with the processing's choices changed,
// impedance_estimate.cpp says which and why). The threshold's interval stays the search range
// when the reflex gain's interval contains 0 (the threshold is then not identified).
JointImpedance withSystematic(const JointFit& fit, const std::vector<JointFit>& variants);

}  // namespace exo::services
