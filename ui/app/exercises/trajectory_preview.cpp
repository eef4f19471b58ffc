#include "ui/app/exercises/trajectory_preview.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QVBoxLayout>

#include "ui/app/common/units.h"
#include "ui/app/exercises/exercise_check.h"
#include "ui/plot/plot_canvas.h"
#include "ui/plot/plot_widget.h"

namespace exo::ui {

TrajectoryPreview::TrajectoryPreview(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("trajectoryPreview"));
    setAccessibleName(tr("Preview of the desired joint angles over the exercise"));
    plot_ = new PlotWidget(this);
    plot_->setObjectName(QStringLiteral("trajectoryPreviewPlot"));
    plot_->setAccessibleName(accessibleName());
    plot_->setGridColumns(1);
    for (int j = 0; j < kJoints; ++j) {
        PlotCanvas& c = plot_->addCanvas();
        c.setTitle(tr("%1: desired angle").arg(ExerciseCheck::jointName(j)));
        c.setYAxis(tr("angle"), tr("°"), 0);
        c.setAntialiasing(true);  // a still picture: smooth curves cost nothing here
        c.addSeries(tr("q_des"), desired_[static_cast<size_t>(j)], {.colorIndex = j});
        low_marker_[static_cast<size_t>(j)] = c.addMarker(tr("range min"), 0.0);
        high_marker_[static_cast<size_t>(j)] = c.addMarker(tr("range max"), 0.0);
    }
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    setMinimumHeight(360);
}

void TrajectoryPreview::setExercise(const Exercise& exercise,
                                    const std::array<JointLimits, kJoints>& limits) {
    const double duration = exercise.duration > 0.0 ? exercise.duration : 1.0;
    std::array<std::vector<report::Sample>, kJoints> points;
    std::array<double, kJoints> lo{}, hi{};
    for (size_t j = 0; j < lo.size(); ++j) {
        lo[j] = toDegrees(limits[j].position_min);
        hi[j] = toDegrees(limits[j].position_max);
    }
    for (int i = 0; i < kPoints; ++i) {
        const double t = duration * i / (kPoints - 1);
        const DesiredState d = desiredAt(exercise, t);
        for (size_t j = 0; j < points.size(); ++j) {
            const double deg = toDegrees(d.q[static_cast<int>(j)]);
            points[j].push_back({t, deg});
            lo[j] = std::min(lo[j], deg);
            hi[j] = std::max(hi[j], deg);
        }
    }
    for (int j = 0; j < kJoints; ++j) {
        const auto ju = static_cast<size_t>(j);
        desired_[ju].replacePoints(points[ju]);  // same object: the canvas keeps it
        PlotCanvas& c = plot_->canvas(j);
        c.setFixedTimeRange(0.0, duration);
        // The allowed range and the curve with a margin; a span of whole 40° so that the
        // four tick intervals fall on round degrees.
        const double bottom = std::floor(lo[ju] / 10.0) * 10.0 - 10.0;
        const double span =
            std::ceil((std::ceil(hi[ju] / 10.0) * 10.0 + 10.0 - bottom) / 40.0) * 40.0;
        c.setYRangeFixed(bottom, bottom + span);
        c.setMarkerValue(low_marker_[ju], toDegrees(limits[ju].position_min));
        c.setMarkerValue(high_marker_[ju], toDegrees(limits[ju].position_max));
    }
    plot_->update();
}

}  // namespace exo::ui
