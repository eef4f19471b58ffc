#pragma once
// A stored session's plots over the whole session (fixed time range): the paper's figures
// as ui/report/session_plot_set.h describes them (the PDF report prints the same). It owns
// the series the canvases point at and builds a fresh PlotWidget for each session.
#include <memory>

#include <QWidget>

#include "services/report/session_series.h"
#include "ui/report/session_plot_set.h"

class QVBoxLayout;

namespace exo::ui {

class PlotWidget;

class HistoryPlots : public QWidget {
    Q_OBJECT
  public:
    // The canvases, in the grid's order (two columns).
    using enum SessionPlot;

    explicit HistoryPlots(QWidget* parent = nullptr);
    ~HistoryPlots() override;

    // `delta`: the ||s|| dead-zone line. An empty series clears the plots.
    void show(std::shared_ptr<const report::SessionSeries> series, double delta);
    void clear();
    PlotWidget* plotWidget() const { return plots_; }
    // The therapist's plots (the default) or the engineer's: the open session's again.
    void setView(PlotView view);

  private:
    std::shared_ptr<const report::SessionSeries> series_;
    std::unique_ptr<SessionPlotData> data_;
    PlotWidget* plots_ = nullptr;
    QVBoxLayout* layout_ = nullptr;
    double delta_ = 0.2;
    PlotView view_ = PlotView::Therapist;
};

}  // namespace exo::ui
