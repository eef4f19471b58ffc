#pragma once
// One joint's least-squares impedance fit (impedance_estimate.h says the method): the columns,
// the threshold's 1-D search, the blocks' sandwich intervals.
#include <vector>

#include <Eigen/Core>

#include "services/estimate/impedance_estimate.h"
#include "services/estimate/impedance_samples.h"

namespace exo::services {

struct JointFit {
    JointImpedance figures;      // fitted = true; samples and single_speed_band left to the caller
    std::vector<double> fitted;  // the model's torque at each row
    std::vector<double> reflex;  // its reflex part, R max(0, |dq| - v_th) sign(dq)
    double residual_rms = 0.0;   // N m
};

// `rows`: the joint's samples in time order; `gravity`: m/s^2; `block_s`: the intervals'
// block length; the threshold is searched from `min_threshold` (rad/s) to 0.9 of the peak speed.
// The caller has checked that the rows support a fit.
// `samples`: where the rows come from (their full-rate velocity and the kernel).
JointFit fitJoint(const ArmSamples& samples, const std::vector<ArmSample>& rows, int joint,
                  double gravity, double block_s, double min_threshold);

}  // namespace exo::services
