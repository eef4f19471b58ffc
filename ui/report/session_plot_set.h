#pragma once
// The paper's figures of one stored session, as the History page shows them and the PDF
// report prints them: desired vs measured angle and tracking error per joint (degrees),
// torques u / u_NN / u_SM per joint (N m), ||s|| with the delta line, ||W_hat||. One
// description of the plots for the screen and for paper: SessionPlotData owns the series
// the canvases point at, setUpSessionPlot() gives a canvas its title, axes and series.
#include <memory>
#include <vector>

#include <QCoreApplication>

#include "services/report/session_series.h"
#include "ui/plot/plot_canvas.h"
#include "ui/plot/series_data.h"

namespace exo::ui {

// The plots, in the grid's order (two columns).
enum SessionPlot {
    ShoulderAngle,
    ElbowAngle,
    ShoulderError,
    ElbowError,
    ShoulderTorque,
    ElbowTorque,
    SNorm,
    WNorm,
    CanvasCount
};

class SessionPlotData {
  public:
    explicit SessionPlotData(const report::SessionSeries& series);
    // An empty series where the channel had no points.
    const SeriesData& data(report::SessionChannel channel) const;
    double t0() const { return t0_; }
    double t1() const { return t1_; }

  private:
    std::vector<std::unique_ptr<SeriesData>> data_;  // by report::SessionChannel; null: no points
    SeriesData empty_;
    double t0_ = 0.0;
    double t1_ = 1.0;
};

// Sets up `canvas` as plot `which` over the whole session; `delta`: the ||s|| dead zone.
// `data` must outlive the canvas.
void setUpSessionPlot(PlotCanvas& canvas, SessionPlot which, const SessionPlotData& data,
                      double delta);

}  // namespace exo::ui
