#include "ui/report/session_plot_set.h"

#include <QLocale>

namespace exo::ui {
namespace {

// One context for screen and paper: the Session page, History and the PDF share the strings.
struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionPlots)
};

}  // namespace

void setUpSessionPlot(PlotCanvas& c, SessionPlot which, const SessionChannelData& data,
                      double delta, PlotView view) {
    const bool engineer = view == PlotView::Engineering;
    using C = report::SessionChannel;
    const auto series = [&data](C channel) -> const SeriesData& {
        return *data[static_cast<std::size_t>(channel)];
    };
    const QString deg = Tr::tr("°");
    const QString nm = Tr::tr("N m");
    const int j = which % 2;  // the angle, error and torque plots alternate shoulder, elbow
    switch (which) {
        case ShoulderAngle:
        case ElbowAngle:
            // Whole titles, not "%1 angle": French puts the joint after the noun.
            c.setTitle(j == 0 ? Tr::tr("Shoulder angle") : Tr::tr("Elbow angle"));
            c.setYAxis(Tr::tr("angle"), deg, 0);
            c.setYRangeAuto(5.0);  // a range of motion of a few degrees is not rescaled
            c.addSeries(engineer ? Tr::tr("desired") : Tr::tr("target"),
                        series(j == 0 ? C::DesiredShoulder : C::DesiredElbow),
                        {.colorIndex = 6, .dashed = true});
            c.addSeries(Tr::tr("measured"), series(j == 0 ? C::MeasuredShoulder : C::MeasuredElbow),
                        {.colorIndex = 0});
            break;
        case ShoulderError:
        case ElbowError:
            c.setTitle(j == 0 ? Tr::tr("Shoulder tracking error") : Tr::tr("Elbow tracking error"));
            c.setYAxis(Tr::tr("error"), deg, 1);
            c.setYRangeAuto(0.5);
            c.addSeries(engineer ? Tr::tr("q_des − q") : Tr::tr("target − measured"),
                        series(j == 0 ? C::ErrorShoulder : C::ErrorElbow), {.colorIndex = 1});
            break;
        case ShoulderTorque:
        case ElbowTorque:
            c.setTitle(j == 0 ? Tr::tr("Shoulder torque") : Tr::tr("Elbow torque"));
            c.setYAxis(Tr::tr("torque"), nm, 1);
            c.setYRangeAuto(1.0);
            c.addSeries(engineer ? Tr::tr("u") : Tr::tr("torque"),
                        series(j == 0 ? C::TorqueShoulder : C::TorqueElbow), {.colorIndex = 6});
            if (!engineer) break;  // the controller's two parts are the engineer's
            c.addSeries(Tr::tr("u_NN"), series(j == 0 ? C::ModelShoulder : C::ModelElbow),
                        {.colorIndex = 0});
            c.addSeries(Tr::tr("u_SM"), series(j == 0 ? C::RobustShoulder : C::RobustElbow),
                        {.colorIndex = 1});
            break;
        case SNorm:
            c.setTitle(Tr::tr("Sliding variable ||s||"));
            c.setYAxis(Tr::tr("||s||"), Tr::tr("rad/s"), 2);
            c.setYRangeAuto(0.1, true);
            c.addSeries(Tr::tr("||s||"), series(C::SNorm), {.colorIndex = 2});
            c.addMarker(Tr::tr("delta = %1").arg(QLocale().toString(delta)), delta);
            break;
        case WNorm:
        case CanvasCount:
            c.setTitle(Tr::tr("Network weights ||W_hat||"));
            c.setYAxis(Tr::tr("||W_hat||"), QString(), 2);
            c.setYRangeAuto(0.1, true);
            c.addSeries(Tr::tr("||W_hat||"), series(C::WNorm), {.colorIndex = 3});
            break;
    }
}

QString stoppedTitle(const QString& title) {
    return Tr::tr("%1: stopped", "a plot's title once the controller stopped").arg(title);
}

bool showsControllerState(SessionPlot which) { return which == SNorm || which == WNorm; }

SessionPlotData::SessionPlotData(const report::SessionSeries& series)
    : empty_(SeriesCapacity{1, 0, 0.1}),
      t0_(series.t_first),
      t1_(series.t_last),
      controller_stopped_(series.controller_stopped_at.has_value()) {
    // The canvas's fixed time range widens [t0, t1] to nice ticks itself.
    if (!(t1_ > t0_)) t1_ = t0_ + 1.0;
    data_.resize(report::kSessionChannels);
    for (std::size_t c = 0; c < data_.size(); ++c) {
        const auto& points = series.channels[c];
        if (!points.empty())
            data_[c] = std::make_unique<SeriesData>(SeriesData::fromPoints(points));
        channels_[c] = data_[c] ? data_[c].get() : &empty_;
    }
}

const SeriesData& SessionPlotData::data(report::SessionChannel channel) const {
    return *channels_[static_cast<std::size_t>(channel)];
}

void setUpSessionPlot(PlotCanvas& canvas, SessionPlot which, const SessionPlotData& data,
                      double delta, PlotView view) {
    canvas.setFixedTimeRange(data.t0(), data.t1());
    setUpSessionPlot(canvas, which, data.channels(), delta, view);
    if (data.controllerStopped() && showsControllerState(which))
        canvas.setTitle(stoppedTitle(canvas.title()));
}

}  // namespace exo::ui
