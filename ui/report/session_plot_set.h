#pragma once
// The paper's figures of a session, described once for the Session page's live plots, the
// History page and the PDF report: desired vs measured angle and tracking error per joint
// (degrees), torques u / u_NN / u_SM per joint (N m), ||s|| with the delta line, ||W_hat||.
// setUpSessionPlot() gives a canvas its title, axes, colours and series; the caller picks the
// time axis (a scrolling window live, the whole session stored). The channels are those of
// services/report/session_channels.h; SessionPlotData holds a stored session's.
#include <array>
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

// Who reads the plots (issue 31). The therapist's view: the angles with their targets, the
// tracking error in degrees and the joint torques, in words a physiotherapist uses. The
// engineering view: the controller's internals as well (u_NN and u_SM in the torque plots,
// ||s|| and ||W_hat||); the PDF's appendix always has them.
enum class PlotView { Therapist, Engineering };

// How many of the plots a view shows: the first ones of SessionPlot's order.
constexpr int plotCount(PlotView view) {
    return view == PlotView::Engineering ? CanvasCount : SNorm;
}

// The series each channel draws from, by report::SessionChannel; none is null.
using SessionChannelData = std::array<const SeriesData*, report::kSessionChannels>;

// Sets up `canvas` as plot `which`; `delta`: the ||s|| dead zone. The series must outlive
// the canvas. Leaves the time axis as it is.
void setUpSessionPlot(PlotCanvas& canvas, SessionPlot which, const SessionChannelData& data,
                      double delta, PlotView view = PlotView::Engineering);

// A stored session's channels as static series, over [t0, t1].
class SessionPlotData {
  public:
    explicit SessionPlotData(const report::SessionSeries& series);
    // An empty series where the channel had no points.
    const SeriesData& data(report::SessionChannel channel) const;
    const SessionChannelData& channels() const { return channels_; }
    double t0() const { return t0_; }
    bool controllerStopped() const { return controller_stopped_; }
    double t1() const { return t1_; }

  private:
    std::vector<std::unique_ptr<SeriesData>> data_;  // by report::SessionChannel; null: no points
    SeriesData empty_;
    SessionChannelData channels_{};
    double t0_ = 0.0;
    double t1_ = 1.0;
    bool controller_stopped_ = false;
};

// A plot's title once the controller stopped (an e-stop, a trip): its line ends there.
QString stoppedTitle(const QString& title);
// Whether plot `which` draws the controller's own state (ends where the controller stopped).
bool showsControllerState(SessionPlot which);

// setUpSessionPlot over the whole stored session (a fixed time range), its ||s|| and
// ||W_hat|| titled stopped when the controller stopped before the log's end.
void setUpSessionPlot(PlotCanvas& canvas, SessionPlot which, const SessionPlotData& data,
                      double delta, PlotView view = PlotView::Engineering);

}  // namespace exo::ui
