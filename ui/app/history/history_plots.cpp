#include "ui/app/history/history_plots.h"

#include <QVBoxLayout>

#include "ui/plot/plot_widget.h"

namespace exo::ui {

HistoryPlots::HistoryPlots(QWidget* parent) : QWidget(parent) {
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
    data_.reset();
    series_.reset();
}

void HistoryPlots::show(std::shared_ptr<const report::SessionSeries> series, double delta) {
    clear();
    delta_ = delta;
    if (!series || series->samples == 0) return;
    series_ = std::move(series);
    data_ = std::make_unique<SessionPlotData>(*series_);
    plots_ = new PlotWidget(this);
    plots_->setObjectName(QStringLiteral("historyPlotWidget"));
    plots_->setAccessibleName(tr("Plots of the open session over the whole session"));
    plots_->setGridColumns(2);
    for (int i = 0; i < plotCount(view_); ++i) {
        setUpSessionPlot(plots_->addCanvas(), static_cast<SessionPlot>(i), *data_, delta, view_);
    }
    layout_->addWidget(plots_);
    plots_->show();
}

void HistoryPlots::setView(PlotView view) {
    if (view == view_) return;
    view_ = view;
    if (series_) show(series_, delta_);
}

}  // namespace exo::ui
