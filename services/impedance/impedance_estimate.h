#pragma once
// What the robot learns about the patient (issue 21): per joint, the passive stiffness K,
// rest angle q0, damping B and the velocity-dependent (reflex) resistance R above a threshold
// speed v_th, fitted offline from a recorded 1 kHz log, each with its 95 % interval.
//
// Method. The arm's torque is the drives' measured torque less the exoskeleton's own model
// (links, rotors, gearbox friction: ArmDynamics::exoAlone). q is differentiated by a smooth
// symmetric kernel (dq and ddq without phase lag, core/estimate/smooth_derivative.h: a
// Savitzky-Golay filter would bias the fit, see there; the recorded dq carries the velocity
// estimate's lag and noise), the torque smoothed by the same kernel, then decimated. Per
// joint, least squares on
//   tau_arm = K q - K q0 + B dq + R max(0, |dq| - v_th) sign(dq) + the arm's rigid-body terms
// (its unknown inertia, Coriolis and gravity, linear in the lumped segment parameters, in the
// same regression), v_th by a 1-D search over the residual. Intervals: a sandwich covariance
// from 1 s blocks of residual scores (at 1 kHz the residual is strongly autocorrelated: the
// naive LS covariance would be far too narrow), v_th by the linearisation of the fit at the
// optimum, q0 by the delta method, Student's t on the blocks' degrees of freedom; each widened
// by a systematic error in quadrature, the figure's largest change over refits with the
// processing's choices changed (impedance_estimate.cpp: the model's bias is of the noise's
// order on a long log, and the noise-only intervals missed the truth in up to half the seeds).
// The catch angle: where, in the fast stretches toward smaller angles, the fast-minus-slow
// resistance (the reflex term left once the rest of the fit is taken off) first reaches half
// its plateau; only when R is significant.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/exercise/assessment_protocol.h"
#include "core/model/arm_dynamics.h"
#include "core/runtime/session_types.h"
#include "db/impedance_reason.h"
#include "services/impedance/motion_log.h"
#include "services/impedance/range_at_torque.h"

namespace exo::services {

struct EstimateFigure {
    double value = 0.0;
    double ci_low = 0.0;  // 95 % interval
    double ci_high = 0.0;
};

struct JointImpedance {
    bool fitted = false;
    db::NotFittedReason why_not;        // when not fitted: too short, too slow, too small a range
                                        // (in English: not_fitted_text.h)
    EstimateFigure stiffness;           // N m / rad
    EstimateFigure damping;             // N m s / rad
    EstimateFigure rest_angle;          // rad
    EstimateFigure reflex_gain;         // N m s / rad
    EstimateFigure reflex_threshold;    // rad/s
    bool threshold_identified = false;  // false: no reflex; reflex_threshold's interval is
                                        // then the whole range searched
    double r2 = 0.0;                    // of the arm's torque
    std::optional<double> catch_angle;  // rad
    std::size_t samples = 0;            // at 1 kHz, used in the fit
    bool single_speed_band = false;     // an ordinary session: wider intervals
    // An assessment's: the passive range of motion at the end-feel torque, fitted or not.
    std::optional<RangeAtTorque> range;
};

struct ImpedanceEstimate {
    std::array<JointImpedance, kJoints> joints;
    bool from_assessment = false;
    // For the report's page: decimated time, measured and fitted arm torque per joint (the
    // samples the joint's fit used; empty when not fitted).
    std::array<std::vector<double>, kJoints> t, measured, fitted;
};

struct EstimateOptions {
    // An assessment's segments (AssessmentProtocol::segments): each joint is fitted on its own
    // stretches and holds. Empty: an ordinary session, every joint on the whole exercise.
    std::vector<AssessmentSegment> segments;
    int filter_half_window = 40;  // samples each side (an 81 ms kernel at 1 kHz)
    int decimation = 10;          // after the filter: 100 Hz into the regression
    double block_s = 1.0;         // s, the blocks of the interval's covariance
    // What a joint's data must show to be fitted.
    double min_motion_s = 10.0;      // s of the joint moving faster than min_speed
    double min_speed = 0.05;         // rad/s; slower rows are also left out of the fit (near
                                     // rest the Coulomb friction turns faster than the log shows)
    double min_range = 0.2;          // rad travelled between its extremes
    std::size_t plot_points = 2000;  // per joint, at most
    // An assessment's: the range reached at the end-feel torque, and why a joint too stiff to
    // stretch far enough for a fit was not fitted (NotFittedCode::TooStiff).
    std::optional<EndFeelSettings> end_feel;

    // Throws std::invalid_argument naming the option.
    void validate() const;
};

// Fits the samples recorded while the session ran (state Running: not the approach, the stop
// or the return); an assessment's segments are timed by the exercise's clock (segmentTime). `exo`:
// the exoskeleton's model as this subject wore it. Throws std::invalid_argument when the options
// are invalid; a joint whose data cannot support a fit comes back with fitted = false and why_not.
ImpedanceEstimate estimateImpedance(const MotionLog& log, const ArmDynamics& exo,
                                    const EstimateOptions& options);

// Why joint `index` of an estimate was not fitted: its reason, NoResult when it has none;
// None when it was fitted.
db::NotFittedReason notFittedReason(const JointImpedance& joint, int index);

// {shoulder: {stiffness: {value, ci_low, ci_high}, damping, rest_angle, reflex_gain,
//  reflex_threshold, r2, fitted, why_not (English), why_not_code ("too_slow", ...; null when
//  fitted), why_not_measured and why_not_needed (null when the code has no figures),
//  catch_angle (null when none), samples, single_speed_band}, elbow: {...}, from_assessment},
//  SI units.
nlohmann::json impedanceJson(const ImpedanceEstimate& estimate);

}  // namespace exo::services
