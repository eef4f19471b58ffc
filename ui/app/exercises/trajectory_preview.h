#pragma once
// The preview of an exercise: q_des(t) of each joint over the whole duration, in
// degrees, with the allowed range drawn as two dashed lines (ui/plot's PlotWidget).
#include <array>

#include <QWidget>

#include "core/exercise/exercise.h"
#include "ui/plot/series_data.h"

namespace exo::ui {

class PlotWidget;

class TrajectoryPreview : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kPoints = 600;  // per joint: smooth at any width the page has

    explicit TrajectoryPreview(QWidget* parent = nullptr);

    // Redraws for `exercise`; `limits`: the range to draw (the subject's or the device's).
    void setExercise(const Exercise& exercise, const std::array<JointLimits, kJoints>& limits);
    PlotWidget* plot() const { return plot_; }

  private:
    PlotWidget* plot_ = nullptr;
    std::array<SeriesData, kJoints> desired_;
    std::array<int, kJoints> low_marker_{};
    std::array<int, kJoints> high_marker_{};
};

}  // namespace exo::ui
