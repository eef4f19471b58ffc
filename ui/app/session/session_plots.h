#pragma once
// The session's live plots: the paper's figures as ui/report/session_plot_set.h describes
// them (History and the PDF report show the same), fed on the GUI thread from the LiveFeed
// drain, painted by the page's ~30 Hz timer; a scrolling 10 s window or the whole session.
// The channels' rings are built once and reused by every session (cleared, not rebuilt):
// their memory is taken as the session fills them, never zero-filled at Start.
#include <memory>
#include <vector>

#include <QWidget>

#include "core/runtime/session_types.h"
#include "services/report/session_channels.h"
#include "ui/plot/series_data.h"
#include "ui/report/session_plot_set.h"

class QCheckBox;
class QVBoxLayout;

namespace exo::ui {

class PlotWidget;

class SessionPlots : public QWidget {
    Q_OBJECT
  public:
    // What each channel keeps: 15 s at 1 kHz (the 10 s window and the feed's bursts) and the
    // whole session in 100 ms buckets (2 h).
    static constexpr SeriesCapacity kLiveCapacity{15'000, 72'000, 0.1};

    explicit SessionPlots(QWidget* parent = nullptr);
    ~SessionPlots() override;

    // Clears every channel for a new session, ||s|| against `delta`.
    void begin(double delta);
    void clear();          // empty plots, as before any session
    bool isEmpty() const;  // no channel holds a sample
    // From the first sample in the safe state (an e-stop, a trip) on, the controller no
    // longer runs: ||s|| and ||W_hat|| are not drawn as the zeros it then reports (the weights
    // were not lost), their lines end at the stop and their titles say "stopped".
    void append(const TelemetrySample& sample);
    void repaintPlots();

    PlotWidget* plotWidget() const { return plot_; }
    // The therapist's plots (the default) or the engineer's; the data is kept.
    void setView(PlotView view);
    PlotView view() const { return view_; }
    const SeriesData& channel(report::SessionChannel c) const {
        return channels_[static_cast<std::size_t>(c)];
    }
    bool stopped() const { return stopped_; }

  private:
    void build();
    void markStopped();  // the controller's plots titled stopped (after an e-stop)

    QVBoxLayout* layout_ = nullptr;
    QCheckBox* whole_ = nullptr;
    PlotWidget* plot_ = nullptr;
    std::vector<SeriesData> channels_;  // by report::SessionChannel; never resized
    SessionChannelData pointers_{};
    double delta_ = 0.2;
    PlotView view_ = PlotView::Therapist;
    bool stopped_ = false;
};

}  // namespace exo::ui
