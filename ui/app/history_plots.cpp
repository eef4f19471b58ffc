#include "ui/app/history_plots.h"

#include <QVBoxLayout>

#include "ui/plot/plot_widget.h"

namespace exo::ui {

HistoryPlots::HistoryPlots(QWidget* parent) : QWidget(parent), empty_(SeriesCapacity{1, 0, 0.1}) {
    setObjectName(QStringLiteral("historyPlots"));
    setAccessibleName(tr("Plots of the open session"));
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(0, 0, 0, 0);
}

HistoryPlots::~HistoryPlots() {
    // The canvases point at data_: the widget goes first.
    delete plots_;
}

void HistoryPlots::clear() {
    delete plots_;
    plots_ = nullptr;
    data_.clear();
    series_.reset();
}

const SeriesData& HistoryPlots::data(HistoryChannel channel) {
    const auto& p = data_[static_cast<std::size_t>(channel)];
    return p ? *p : empty_;
}

void HistoryPlots::show(std::shared_ptr<const HistorySeries> series, double delta) {
    clear();
    if (!series || series->samples == 0) return;
    series_ = std::move(series);
    data_.resize(kHistoryChannels);
    for (int c = 0; c < kHistoryChannels; ++c) {
        const auto& points = series_->channels[static_cast<std::size_t>(c)];
        if (!points.empty()) {
            data_[static_cast<std::size_t>(c)] =
                std::make_unique<SeriesData>(SeriesData::fromPoints(points));
        }
    }
    build(series_->t_first, series_->t_last, delta);
}

void HistoryPlots::build(double t0, double t1, double delta) {
    plots_ = new PlotWidget(this);
    plots_->setObjectName(QStringLiteral("historyPlotWidget"));
    plots_->setAccessibleName(tr("Plots of the open session over the whole session"));
    plots_->setGridColumns(2);
    using C = HistoryChannel;
    auto canvas = [&](const QString& title, const QString& label, const QString& unit,
                      int decimals) -> PlotCanvas& {
        PlotCanvas& c = plots_->addCanvas();
        c.setTitle(title);
        c.setYAxis(label, unit, decimals);
        c.setFixedTimeRange(t0, t1 > t0 ? t1 : t0 + 1.0);
        return c;
    };
    const QString deg = tr("°");
    const QString nm = tr("N m");
    // Whole titles, not "%1 angle": French puts the joint after the noun.
    const QString angle[2] = {tr("Shoulder angle"), tr("Elbow angle")};
    const QString error[2] = {tr("Shoulder tracking error"), tr("Elbow tracking error")};
    const QString torque[2] = {tr("Shoulder torque"), tr("Elbow torque")};
    for (int j = 0; j < 2; ++j) {
        PlotCanvas& c = canvas(angle[j], tr("angle"), deg, 0);
        c.setYRangeAuto(2.0);
        c.addSeries(tr("desired"), data(j == 0 ? C::DesiredShoulder : C::DesiredElbow),
                    {.colorIndex = 6, .dashed = true});
        c.addSeries(tr("measured"), data(j == 0 ? C::MeasuredShoulder : C::MeasuredElbow),
                    {.colorIndex = 0});
    }
    for (int j = 0; j < 2; ++j) {
        PlotCanvas& c = canvas(error[j], tr("error"), deg, 1);
        c.setYRangeAuto(0.5);
        c.addSeries(tr("q_des − q"), data(j == 0 ? C::ErrorShoulder : C::ErrorElbow),
                    {.colorIndex = 1});
    }
    for (int j = 0; j < 2; ++j) {
        PlotCanvas& c = canvas(torque[j], tr("torque"), nm, 1);
        c.setYRangeAuto(1.0);
        c.addSeries(tr("u"), data(j == 0 ? C::TorqueShoulder : C::TorqueElbow), {.colorIndex = 6});
        c.addSeries(tr("u_NN"), data(j == 0 ? C::ModelShoulder : C::ModelElbow), {.colorIndex = 0});
        c.addSeries(tr("u_SM"), data(j == 0 ? C::RobustShoulder : C::RobustElbow),
                    {.colorIndex = 1});
    }
    PlotCanvas& s = canvas(tr("Sliding variable ||s||"), tr("||s||"), QString(), 2);
    s.setYRangeAuto(0.1);
    s.addSeries(tr("||s||"), data(C::SNorm), {.colorIndex = 2});
    s.addMarker(tr("delta = %1").arg(delta), delta);
    PlotCanvas& w = canvas(tr("Network weights ||W_hat||"), tr("||W_hat||"), QString(), 2);
    w.setYRangeAuto(0.1);
    w.addSeries(tr("||W_hat||"), data(C::WNorm), {.colorIndex = 3});
    layout_->addWidget(plots_);
    plots_->show();
}

}  // namespace exo::ui
