#pragma once
// A desired joint trajectory for the headless closed loop: an exercise (sinusoids in
// joint space) or the payload arm's Cartesian straight line of seed 001.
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
    explicit ExerciseTrajectory(const Exercise& exercise) : exercise_(exercise) {}
    DesiredState at(double t) const noexcept override { return desiredAt(exercise_, t); }
    Vec2 start() const noexcept override { return startPosition(exercise_); }

  private:
    const Exercise& exercise_;
};

}  // namespace exo
