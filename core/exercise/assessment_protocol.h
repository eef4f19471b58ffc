#pragma once
// The passive stretch assessment (issue 21; issue 30: stopped at the patient's end-feel): per
// joint, one joint at a time with the other held at the rest posture, constant-velocity
// stretches from the rest posture toward each end of the allowed range (less a margin): slow
// there and back, fast there and back, each followed by a hold, the whole repeated. A stretch
// ends where the joint's passive torque reaches its end-feel torque or the drive's torque nears
// its limit (EndFeelWatch, fed by observe() every cycle), whichever comes first, before the
// allowed range: it slows to a hold from where it is, and what follows is planned again from
// there. A fast stretch never goes past where the slow one before it stopped. Every move starts
// and ends at rest with its velocity following a smootherstep, so the acceleration stays
// continuous and below the joint's limit. Between the two joints' blocks a rest-to-rest quintic
// brings the first joint back to the rest posture (a transit, not fitted).
// The segments say which joint moves, at which speed band and when, and why each stretch ended,
// so that an estimate can tell slow from fast and read the range reached. Times are the
// exercise's clock tau (0 at the end of the approach).
#include <array>
#include <atomic>
#include <vector>

#include "core/exercise/end_feel_watch.h"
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
    // N m per joint (shoulder, elbow): where a stretch ends (config assessment.end_feel_torque).
    Vec2 end_feel_torque = Vec2(10.0, 8.0);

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
    StretchEnd ended_by = StretchEnd::Plan;  // a stretch's end
};

// The fast stretch never goes above this share of the lowest velocity limit.
inline constexpr double kAssessmentVelocityShare = 0.9;
// Nor does any acceleration above this share of the joint's acceleration limit.
inline constexpr double kAssessmentAccelerationShare = 0.8;
// Where the arm rests and each joint is held while the other is stretched: hanging, the elbow
// at 45 degrees (where the preset exercise starts and every session ends), kept inside the
// stretched range.
inline constexpr double kAssessmentRestShoulder = 0.0;
inline constexpr double kAssessmentRestElbow = 0.7853981633974483;

class AssessmentProtocol final : public Trajectory {
  public:
    // `range`: the session's range of motion (position, velocity and acceleration limits per
    // joint); `velocity_limit`: the safety supervisor's. Throws std::invalid_argument when the
    // options are invalid or the range, less its margins, leaves nothing to stretch through.
    // Without watchEndFeel() every stretch goes to the edge of the range.
    AssessmentProtocol(const AssessmentOptions& options,
                       const std::array<JointLimits, kJoints>& range, const Vec2& velocity_limit);
    AssessmentProtocol(const AssessmentProtocol& other);
    AssessmentProtocol& operator=(const AssessmentProtocol&) = delete;

    // Also notes t as the protocol's clock, for observe() (the session's real-time thread is
    // the only caller while it runs).
    DesiredState at(double t) const noexcept override;
    Vec2 start() const noexcept override { return rest_; }

    // As planned now: it shrinks as stretches end at the patient's end-feel.
    double duration() const noexcept { return duration_.load(std::memory_order_acquire); }
    // As planned now (read once the session has ended while it ran).
    const std::vector<AssessmentSegment>& segments() const noexcept { return segments_; }
    // The options as run: the fast velocity after clamping.
    const AssessmentOptions& options() const noexcept { return options_; }
    // The stretched interval of each joint, rad, and where it is held while the other moves.
    double lowEnd(int joint) const noexcept { return low_[joint]; }
    double highEnd(int joint) const noexcept { return high_[joint]; }
    double heldAt(int joint) const noexcept { return rest_[joint]; }

    // The session's: each stretch watched by `watch` (it must outlive the session).
    void watchEndFeel(EndFeelWatch* watch) noexcept { watch_ = watch; }
    // Real-time, every cycle before the trajectory's next state: the drives' reading. Ends the
    // stretch in progress at the end-feel or near the drive's limit and plans the rest from
    // there. noexcept, no allocation (the plan's storage is reserved at construction).
    void observe(const Vec2& q, const Vec2& dq, const Vec2& torque) noexcept;
    // The protocol's clock has passed its last piece (any thread).
    bool finished() const noexcept { return finished_.load(std::memory_order_acquire); }

  private:
    struct Step {
        enum class Kind { Stretch, Hold, Transit } kind = Kind::Hold;
        int joint = -1;
        AssessmentBand band = AssessmentBand::Hold;
        double direction = 0.0;  // +1 toward the high end, -1 toward the low end
    };
    struct Piece {
        int step = 0;
        double start = 0.0;
        double duration = 0.0;
        int joint = -1;  // stretch: the joint moving; -1: a transit (or a hold)
        Vec2 from = Vec2::Zero();
        double distance = 0.0;  // signed, stretch only, as planned
        double speed = 0.0;     // |V|, stretch only
        double ramp = 0.0;      // s of smootherstep at each end, stretch only
        QuinticMove transit;    // transit only
        // Ended early: from `stop_at` s in, a smootherstep down from `stop_speed` over
        // `stop_ramp`, having covered `stop_covered` until then.
        bool stopped = false;
        double stop_at = 0.0, stop_speed = 0.0, stop_ramp = 0.0, stop_covered = 0.0;
        bool extent_noted = false;  // a slow stretch's end taken as the fast one's limit
    };
    struct Motion {
        double s = 0.0, v = 0.0, a = 0.0;  // covered, speed, acceleration along the stretch
    };

    void buildSteps();
    // Plans steps [first, end) from `start` s at `posture`, replacing pieces [piece, end).
    void plan(std::size_t piece, int first, double start, Vec2 posture);
    void addStretch(const Step& step, int index, double start, Vec2& posture);
    void addPiece(const Piece& piece, const AssessmentSegment& segment);
    Motion motion(const Piece& p, double elapsed) const noexcept;
    DesiredState pieceAt(const Piece& p, double elapsed) const noexcept;
    int pieceIndex(double t) const noexcept;
    void endStretch(std::size_t index, double elapsed, StretchEnd why) noexcept;
    void noteSlowExtent(std::size_t index) noexcept;
    Vec2 endOf(const Piece& p) const noexcept;

    AssessmentOptions options_;
    std::array<double, kJoints> low_{}, high_{}, acceleration_{};
    Vec2 rest_ = Vec2::Zero();
    // Where the last slow stretch toward each end stopped: the fast ones' limits.
    std::array<double, kJoints> reached_low_{}, reached_high_{};
    std::vector<Step> steps_;
    std::vector<Piece> pieces_;
    std::vector<AssessmentSegment> segments_;
    std::atomic<double> duration_{0.0};
    std::atomic<bool> finished_{false};
    EndFeelWatch* watch_ = nullptr;
    mutable double now_ = 0.0;  // the last t asked for: the protocol's clock
};

}  // namespace exo
