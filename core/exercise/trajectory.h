#pragma once
// A desired joint trajectory for a session: an exercise (sinusoids in joint space) or the
// payload arm's Cartesian straight line of seed 001. SessionTrajectory adds pause, stop
// and the return to rest on top of it.
#include <utility>

#include "core/exercise/exercise.h"

namespace exo {

class Trajectory {
  public:
    virtual ~Trajectory() = default;
    virtual DesiredState at(double t) const noexcept = 0;
    // Where the arm starts, at rest.
    virtual Vec2 start() const noexcept = 0;
};

class ExerciseTrajectory final : public Trajectory {
  public:
    explicit ExerciseTrajectory(Exercise exercise) : exercise_(std::move(exercise)) {}
    DesiredState at(double t) const noexcept override { return desiredAt(exercise_, t); }
    Vec2 start() const noexcept override { return startPosition(exercise_); }
    const Exercise& exercise() const noexcept { return exercise_; }

  private:
    Exercise exercise_;  // a copy: the trajectory outlives whatever it was made from
};

}  // namespace exo
