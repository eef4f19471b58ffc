#include "ui/report/session_plot_set.h"

namespace exo::ui {
namespace {

// Translations keep the History page's context: one set of strings for screen and paper.
struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::HistoryPlots)
};

}  // namespace

SessionPlotData::SessionPlotData(const report::SessionSeries& series)
    : empty_(SeriesCapacity{1, 0, 0.1}), t0_(series.t_first), t1_(series.t_last) {
    // The canvas's fixed time range widens [t0, t1] to nice ticks itself.
    if (!(t1_ > t0_)) t1_ = t0_ + 1.0;
    data_.resize(report::kSessionChannels);
    for (int c = 0; c < report::kSessionChannels; ++c) {
        const auto& points = series.channels[static_cast<std::size_t>(c)];
        if (!points.empty()) {
            data_[static_cast<std::size_t>(c)] =
                std::make_unique<SeriesData>(SeriesData::fromPoints(points));
        }
    }
}

const SeriesData& SessionPlotData::data(report::SessionChannel channel) const {
    const auto& p = data_[static_cast<std::size_t>(channel)];
    return p ? *p : empty_;
}

void setUpSessionPlot(PlotCanvas& c, SessionPlot which, const SessionPlotData& data, double delta) {
    using C = report::SessionChannel;
    c.setFixedTimeRange(data.t0(), data.t1());
    const QString deg = Tr::tr("°");
    const QString nm = Tr::tr("N m");
    const int j = which % 2;  // the angle, error and torque plots alternate shoulder, elbow
    switch (which) {
        case ShoulderAngle:
        case ElbowAngle:
            // Whole titles, not "%1 angle": French puts the joint after the noun.
            c.setTitle(j == 0 ? Tr::tr("Shoulder angle") : Tr::tr("Elbow angle"));
            c.setYAxis(Tr::tr("angle"), deg, 0);
            c.setYRangeAuto(2.0);
            c.addSeries(Tr::tr("desired"), data.data(j == 0 ? C::DesiredShoulder : C::DesiredElbow),
                        {.colorIndex = 6, .dashed = true});
            c.addSeries(Tr::tr("measured"),
                        data.data(j == 0 ? C::MeasuredShoulder : C::MeasuredElbow),
                        {.colorIndex = 0});
            break;
        case ShoulderError:
        case ElbowError:
            c.setTitle(j == 0 ? Tr::tr("Shoulder tracking error") : Tr::tr("Elbow tracking error"));
            c.setYAxis(Tr::tr("error"), deg, 1);
            c.setYRangeAuto(0.5);
            c.addSeries(Tr::tr("q_des − q"), data.data(j == 0 ? C::ErrorShoulder : C::ErrorElbow),
                        {.colorIndex = 1});
            break;
        case ShoulderTorque:
        case ElbowTorque:
            c.setTitle(j == 0 ? Tr::tr("Shoulder torque") : Tr::tr("Elbow torque"));
            c.setYAxis(Tr::tr("torque"), nm, 1);
            c.setYRangeAuto(1.0);
            c.addSeries(Tr::tr("u"), data.data(j == 0 ? C::TorqueShoulder : C::TorqueElbow),
                        {.colorIndex = 6});
            c.addSeries(Tr::tr("u_NN"), data.data(j == 0 ? C::ModelShoulder : C::ModelElbow),
                        {.colorIndex = 0});
            c.addSeries(Tr::tr("u_SM"), data.data(j == 0 ? C::RobustShoulder : C::RobustElbow),
                        {.colorIndex = 1});
            break;
        case SNorm:
            c.setTitle(Tr::tr("Sliding variable ||s||"));
            c.setYAxis(Tr::tr("||s||"), QString(), 2);
            c.setYRangeAuto(0.1, true);
            c.addSeries(Tr::tr("||s||"), data.data(C::SNorm), {.colorIndex = 2});
            c.addMarker(Tr::tr("delta = %1").arg(delta), delta);
            break;
        case WNorm:
        case CanvasCount:
            c.setTitle(Tr::tr("Network weights ||W_hat||"));
            c.setYAxis(Tr::tr("||W_hat||"), QString(), 2);
            c.setYRangeAuto(0.1, true);
            c.addSeries(Tr::tr("||W_hat||"), data.data(C::WNorm), {.colorIndex = 3});
            break;
    }
}

}  // namespace exo::ui
