#pragma once
// The passive stretch assessment (issue 21): per joint, one joint at a time with the other
// held, constant-velocity stretches through the allowed range (less a margin at each end):
// slow there and back, fast there and back, each followed by a hold, the whole repeated.
// Every move starts and ends at rest with its velocity following a smootherstep, so the
// acceleration stays continuous and below the joint's limit. Between the two joints' blocks
// a rest-to-rest quintic moves the arm to the second block's start (a transit, not fitted).
// The segments say which joint moves, at which speed band and when, so that an estimate can
// tell slow from fast. Times are the session's exercise time (0 at the end of the approach).
#include <array>
#include <vector>

#include "core/exercise/quintic_move.h"
#include "core/exercise/trajectory.h"
#include "core/model/plant_params.h"

namespace exo {

struct AssessmentOptions {
    double slow_velocity = 0.17453292519943295;  // rad/s (10 deg/s)
    double fast_velocity = 1.5707963267948966;   // rad/s (90 deg/s), clamped below the limit
    double hold_s = 1.0;                         // s at rest after each stretch
    int repeats = 3;
    double margin = 0.1;  // rad kept from each end of the allowed range

    // Throws std::invalid_argument naming the option and its valid range.
    void validate() const;
    bool operator==(const AssessmentOptions&) const = default;
};

enum class AssessmentBand { Slow, Fast, Hold, Transit };
const char* toString(AssessmentBand band) noexcept;

struct AssessmentSegment {
    int joint = -1;  // the joint stretched (or held after a stretch); -1 for a transit
    AssessmentBand band = AssessmentBand::Transit;
    double start = 0.0;     // s
    double end = 0.0;       // s
    double velocity = 0.0;  // rad/s, signed, on the constant-velocity part (0: hold, transit)
};

// The fast stretch never goes above this share of the lowest velocity limit.
inline constexpr double kAssessmentVelocityShare = 0.9;
// Nor does any acceleration above this share of the joint's acceleration limit.
inline constexpr double kAssessmentAccelerationShare = 0.8;

class AssessmentProtocol final : public Trajectory {
  public:
    // `range`: the session's range of motion (position, velocity and acceleration limits per
    // joint); `velocity_limit`: the safety supervisor's. Throws std::invalid_argument when the
    // options are invalid or the range, less its margins, leaves nothing to stretch through.
    AssessmentProtocol(const AssessmentOptions& options,
                       const std::array<JointLimits, kJoints>& range, const Vec2& velocity_limit);

    DesiredState at(double t) const noexcept override;
    Vec2 start() const noexcept override { return start_; }

    double duration() const noexcept { return duration_; }
    const std::vector<AssessmentSegment>& segments() const noexcept { return segments_; }
    // The options as run: the fast velocity after clamping.
    const AssessmentOptions& options() const noexcept { return options_; }
    // The stretched interval of each joint, rad, and where it is held while the other moves.
    double lowEnd(int joint) const noexcept { return low_[joint]; }
    double highEnd(int joint) const noexcept { return high_[joint]; }
    double heldAt(int joint) const noexcept { return held_[joint]; }

  private:
    struct Piece {
        double start = 0.0;
        double duration = 0.0;
        int joint = -1;  // stretch: the joint moving; -1: a transit (or a hold)
        Vec2 from = Vec2::Zero();
        double distance = 0.0;  // signed, stretch only
        double speed = 0.0;     // |V|, stretch only
        double ramp = 0.0;      // s of smootherstep at each end, stretch only
        QuinticMove transit;    // transit only
    };

    void addStretch(int joint, double to, double speed, AssessmentBand band);
    void addHold(int joint);
    void addTransit(const Vec2& to);
    DesiredState stretchAt(const Piece& p, double elapsed) const noexcept;

    AssessmentOptions options_;
    std::array<double, kJoints> low_{}, high_{}, held_{}, acceleration_{};
    Vec2 start_ = Vec2::Zero();
    Vec2 posture_ = Vec2::Zero();  // where the arm is after the last piece added
    double duration_ = 0.0;
    std::vector<Piece> pieces_;
    std::vector<AssessmentSegment> segments_;
};

}  // namespace exo
