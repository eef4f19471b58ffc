#pragma once
// The joint's passive range of motion at its end-feel torque, as an assessment reached it (as
// the Lokomat's L-ROM reports it): per joint the mean of where its slow stretches toward each
// end stopped (measured angles), why each end stopped there (the end-feel, the drive's limit,
// or the edge of the allowed range: then the range is at least that) and the tissue's
// resistance there (the measured torque less the rigid arm, core/exercise/end_feel_watch.h).
#include <array>
#include <optional>
#include <vector>

#include "core/exercise/assessment_protocol.h"
#include "core/exercise/end_feel_watch.h"
#include "core/model/arm_dynamics.h"
#include "services/impedance/motion_log.h"

namespace exo::services {

// What the estimate needs of an assessment beyond its segments.
struct EndFeelSettings {
    ArmDynamics rigid;                          // EndFeelWatch::rigidArm of the plant and subject
    Vec2 torque;                                // N m, the end-feel torque per joint
    std::array<double, kJoints> low{}, high{};  // the protocol's stretched interval, rad
};

struct RangeEnd {
    double angle = 0.0;  // rad, measured: the mean over the slow stretches toward this end
    StretchEnd ended_by = StretchEnd::Plan;
    double torque = 0.0;  // N m, the resistance there, positive against the stretch
};

struct RangeAtTorque {
    RangeEnd low, high;
    double end_feel_torque = 0.0;  // N m, the joint's
    double range() const noexcept { return high.angle - low.angle; }
    // Whether either end stopped before the allowed range: the patient's, not the device's.
    bool stoppedShort() const noexcept {
        return low.ended_by != StretchEnd::Plan || high.ended_by != StretchEnd::Plan;
    }
};

// The sample's time as segments count it: tau when the log has it, else t.
double segmentTime(const MotionSample& s) noexcept;

// None when the joint has no slow stretch toward both ends in the log.
std::optional<RangeAtTorque> rangeAtTorque(const MotionLog& log,
                                           const std::vector<AssessmentSegment>& segments,
                                           const EndFeelSettings& settings, int joint);

}  // namespace exo::services
