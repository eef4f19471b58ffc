#include "services/impedance/impedance_estimate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "services/impedance/catch_angle.h"
#include "services/impedance/impedance_samples.h"
#include "services/impedance/joint_fit.h"

namespace exo::services {
namespace {

constexpr double kThresholdAboveSlow = 1.25;

// The segment (index) of joint `joint` holding time t, or -1: stretches and their holds.
int segmentOf(const std::vector<AssessmentSegment>& segments, int joint, double t) {
    const auto it =
        std::upper_bound(segments.begin(), segments.end(), t,
                         [](double time, const AssessmentSegment& s) { return time < s.start; });
    if (it == segments.begin()) return -1;
    const auto& s = *(it - 1);
    if (s.joint != joint || t >= s.end) return -1;
    return static_cast<int>(it - 1 - segments.begin());
}

// Why the joint's samples cannot support a fit, or None when they can.
db::NotFittedReason whyNot(const std::vector<ArmSample>& rows, int joint, double period,
                           const EstimateOptions& o) {
    using db::NotFittedCode;
    if (rows.empty()) return {NotFittedCode::NoSamples, joint};
    double peak = 0.0, low = rows.front().q[joint], high = low;
    std::size_t moving = 0;
    for (const ArmSample& a : rows) {
        const double speed = std::fabs(a.dq[joint]);
        peak = std::max(peak, speed);
        if (speed > o.min_speed) ++moving;
        low = std::min(low, a.q[joint]);
        high = std::max(high, a.q[joint]);
    }
    if (peak <= o.min_speed) return {NotFittedCode::TooSlow, joint, peak, o.min_speed};
    const double moving_s = static_cast<double>(moving) * period;
    if (moving_s < o.min_motion_s) {
        return {NotFittedCode::TooShort, joint, moving_s, o.min_motion_s};
    }
    if (high - low < o.min_range) {
        return {NotFittedCode::TooSmallRange, joint, high - low, o.min_range};
    }
    return {NotFittedCode::None, joint};
}

// A joint whose stretches met the patient's end-feel before it moved far or long enough for a
// fit: too stiff, with the range it reached and the resistance there.
db::NotFittedReason tooStiff(const db::NotFittedReason& why,
                             const std::optional<RangeAtTorque>& range, const EstimateOptions& o) {
    // Said so when the range reached is what a fit lacks; a range wide enough moved too briefly
    // (a protocol too short) keeps its own reason.
    const bool short_of =
        why.code == db::NotFittedCode::TooSmallRange || why.code == db::NotFittedCode::TooShort;
    if (!short_of || !range || !range->stoppedShort() || range->range() >= o.min_range) return why;
    db::NotFittedReason r{db::NotFittedCode::TooStiff, why.joint, range->range(), o.min_range};
    r.torque = std::max(range->low.torque, range->high.torque);
    return r;
}

// Where the threshold's search starts: above an assessment's slow stretches (meant to be
// passive), else a fifth of the joint's peak speed.
double minThreshold(const std::vector<ArmSample>& rows,
                    const std::vector<AssessmentSegment>& segments, int joint) {
    double slow = 0.0;
    for (const AssessmentSegment& s : segments) {
        if (s.joint == joint && s.band == AssessmentBand::Slow) {
            slow = std::max(slow, std::fabs(s.velocity));
        }
    }
    if (slow > 0.0) return kThresholdAboveSlow * slow;
    double peak = 0.0;
    for (const ArmSample& a : rows) peak = std::max(peak, std::fabs(a.dq[joint]));
    return 0.2 * peak;
}

}  // namespace

void EstimateOptions::validate() const {
    if (filter_half_window < 2 || filter_half_window > 500) {
        throw std::invalid_argument(fmt::format(
            "estimate filter_half_window must be 2 to 500 samples (got {})", filter_half_window));
    }
    if (decimation < 1 || decimation > filter_half_window) {
        throw std::invalid_argument(
            fmt::format("estimate decimation must be 1 to the filter's half window, {} (got {})",
                        filter_half_window, decimation));
    }
    if (!(block_s > 0.0) || !(min_motion_s >= 0.0) || !(min_speed > 0.0) || !(min_range >= 0.0)) {
        throw std::invalid_argument(
            "estimate block_s and min_speed must be positive, min_motion_s and min_range zero "
            "or positive");
    }
    for (std::size_t i = 1; i < segments.size(); ++i) {
        if (segments[i].start < segments[i - 1].start) {
            throw std::invalid_argument("estimate segments must be in time order");
        }
    }
}

db::NotFittedReason notFittedReason(const JointImpedance& joint, int index) {
    if (joint.fitted) return {db::NotFittedCode::None, index};
    if (joint.why_not.code == db::NotFittedCode::None) return {db::NotFittedCode::NoResult, index};
    db::NotFittedReason r = joint.why_not;
    r.joint = index;
    return r;
}

ImpedanceEstimate estimateImpedance(const MotionLog& log, const ArmDynamics& exo,
                                    const EstimateOptions& o) {
    o.validate();
    const ArmSamples all = armSamples(log, exo, o.filter_half_window, o.decimation);
    // The systematic part of the intervals. The noise-only intervals (the blocks' sandwich)
    // leave out what the model and the processing get wrong by a fixed amount (the gearbox's
    // Coulomb friction left near rest, the kernel's smoothing of the ramps, the PD's lag), of
    // the same order as the noise on a long log: a sensitivity analysis measures it on the
    // data. Each joint is fitted again with the slow-row cut-off doubled, with the kernel
    // twice as wide, and (an assessment) on its slow and its fast stretches apart; the largest
    // change of each figure is added to its standard error in quadrature (withSystematic).
    // The refits search the threshold only near the fit's (cheap: the fit's time about
    // triples); a jackknife over the repeats would miss a bias common to them all.
    const ArmSamples wide = armSamples(log, exo, 2 * o.filter_half_window, o.decimation);
    ImpedanceEstimate est;
    est.from_assessment = !o.segments.empty();
    // The joint's rows of `from` (an assessment: its stretches and holds), and their segments.
    const auto jointRows = [&](const ArmSamples& from, int j, std::vector<int>& segment) {
        std::vector<ArmSample> rows;
        segment.clear();
        for (const ArmSample& a : from.samples) {
            const int s = est.from_assessment ? segmentOf(o.segments, j, a.t) : -1;
            if (est.from_assessment && s < 0) continue;
            rows.push_back(a);
            segment.push_back(s);
        }
        return rows;
    };
    // Near rest the gearbox's Coulomb friction turns within a few hundredths of a rad/s,
    // faster than the log resolves: those rows would bias the spring; the fit leaves them.
    const auto moving = [](std::vector<ArmSample>& rows, std::vector<int>& segment, int j,
                           double min_speed) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (std::fabs(rows[i].dq[j]) < min_speed) continue;
            rows[kept] = rows[i];
            segment[kept++] = segment[i];
        }
        rows.resize(kept);
        segment.resize(kept);
    };
    for (int j = 0; j < kJoints; ++j) {
        std::vector<int> segment;
        std::vector<ArmSample> rows = jointRows(all, j, segment);
        JointImpedance& ji = est.joints[j];
        ji.single_speed_band = !est.from_assessment;
        std::optional<RangeAtTorque> range;
        if (o.end_feel) range = rangeAtTorque(log, o.segments, *o.end_feel, j);
        ji.range = range;
        ji.why_not = whyNot(rows, j, all.period, o);
        if (ji.why_not.code != db::NotFittedCode::None) {
            ji.why_not = tooStiff(ji.why_not, range, o);
            continue;
        }
        std::vector<ArmSample> faster = rows;
        std::vector<int> faster_segment = segment;
        moving(rows, segment, j, o.min_speed);
        moving(faster, faster_segment, j, 2.0 * o.min_speed);
        std::vector<int> wide_segment;
        std::vector<ArmSample> wide_rows = jointRows(wide, j, wide_segment);
        moving(wide_rows, wide_segment, j, o.min_speed);
        const double min_threshold = minThreshold(rows, o.segments, j);
        const JointFit fit = fitJoint(all, rows, j, exo.gravity(), o.block_s, min_threshold);
        std::vector<JointFit> variants;
        // A refit with too few rows would measure its own noise, not the processing's bias.
        constexpr std::size_t kMinVariantRows = 100;
        const auto refit = [&](const ArmSamples& from, const std::vector<ArmSample>& r) {
            if (r.size() < kMinVariantRows) return;
            variants.push_back(fitJoint(from, r, j, exo.gravity(), o.block_s, min_threshold,
                                        fit.value[kFigThreshold]));
        };
        refit(all, faster);
        refit(wide, wide_rows);
        // An assessment's slow and fast stretches fitted apart: the spring (K, q0) must agree
        // between them when the model holds; what the model misses with speed (friction, the
        // PD's lag) shows as their difference. B and the reflex are not compared: within the
        // fast stretches alone the damper and the reflex are nearly collinear.
        if (est.from_assessment) {
            for (const AssessmentBand band : {AssessmentBand::Slow, AssessmentBand::Fast}) {
                std::vector<ArmSample> part;
                for (std::size_t i = 0; i < rows.size(); ++i) {
                    if (o.segments[static_cast<std::size_t>(segment[i])].band == band) {
                        part.push_back(rows[i]);
                    }
                }
                const std::size_t before = variants.size();
                refit(all, part);
                if (variants.size() > before) {
                    JointFit& v = variants.back();
                    for (const int i : {kFigDamping, kFigReflexGain, kFigThreshold}) {
                        v.value[i] = fit.value[i];
                    }
                }
            }
        }
        ji = withSystematic(fit, variants);
        ji.range = range;
        ji.single_speed_band = !est.from_assessment;
        ji.samples = rows.size() * static_cast<std::size_t>(o.decimation);
        if (est.from_assessment) {
            ji.catch_angle = catchAngle(rows, segment, o.segments, j, fit);
        }
        const std::size_t every =
            std::max<std::size_t>(1, rows.size() / std::max<std::size_t>(1, o.plot_points) + 1);
        for (std::size_t i = 0; i < rows.size(); i += every) {
            est.t[j].push_back(rows[i].t);
            est.measured[j].push_back(rows[i].tau[j]);
            est.fitted[j].push_back(fit.fitted[i]);
        }
    }
    return est;
}

}  // namespace exo::services
