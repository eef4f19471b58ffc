#pragma once
// A stored session's plots over the whole session (fixed time range), the paper's
// figures: desired vs measured angle and tracking error per joint (degrees), torques
// u / u_NN / u_SM per joint (N m), ||s|| with the delta line, ||W_hat||. It owns the
// series the canvases point at and builds a fresh PlotWidget for each session.
#include <memory>
#include <vector>

#include <QWidget>

#include "ui/app/history_series.h"
#include "ui/plot/series_data.h"

class QVBoxLayout;

namespace exo::ui {

class PlotWidget;

class HistoryPlots : public QWidget {
    Q_OBJECT
  public:
    // The canvases, in the grid's order (two columns).
    enum Canvas {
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

    explicit HistoryPlots(QWidget* parent = nullptr);
    ~HistoryPlots() override;

    // `delta`: the ||s|| dead-zone line. An empty series clears the plots.
    void show(std::shared_ptr<const HistorySeries> series, double delta);
    void clear();
    PlotWidget* plotWidget() const { return plots_; }

  private:
    const SeriesData& data(HistoryChannel channel);
    void build(double t0, double t1, double delta);

    std::shared_ptr<const HistorySeries> series_;
    // Indexed by HistoryChannel; null where the channel has no points.
    std::vector<std::unique_ptr<SeriesData>> data_;
    SeriesData empty_;
    PlotWidget* plots_ = nullptr;
    QVBoxLayout* layout_ = nullptr;
};

}  // namespace exo::ui
