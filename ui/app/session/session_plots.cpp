#include "ui/app/session/session_plots.h"

#include <algorithm>

#include <QCheckBox>
#include <QVBoxLayout>

#include "services/report/session_channels.h"
#include "ui/plot/plot_widget.h"

namespace exo::ui {

SessionPlots::SessionPlots(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("sessionPlots"));
    setAccessibleName(tr("Live plots"));
    channels_.reserve(report::kSessionChannels);  // the canvases keep pointers into it
    for (std::size_t c = 0; c < pointers_.size(); ++c) {
        pointers_[c] = &channels_.emplace_back(kLiveCapacity);
    }
    whole_ = new QCheckBox(tr("Show the whole session (else the last 10 s)"), this);
    whole_->setObjectName(QStringLiteral("sessionWholeSessionCheck"));
    whole_->setAccessibleName(tr("Show the whole session"));
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->addWidget(whole_);
    connect(whole_, &QCheckBox::toggled, this, [this](bool on) {
        plot_->setWholeSession(on);
        plot_->update();
    });
    build();
}

SessionPlots::~SessionPlots() = default;

void SessionPlots::build() {
    // New canvases (the delta line may have moved) over the same channels.
    auto* old = plot_;
    plot_ = new PlotWidget(this);
    plot_->setObjectName(QStringLiteral("sessionPlotWidget"));
    plot_->setAccessibleName(tr("Live plots of the session"));
    if (old != nullptr) {
        layout_->replaceWidget(old, plot_);
        delete old;
    } else {
        layout_->addWidget(plot_, 1);
    }
    plot_->setGridColumns(2);
    // Up to four rows of 88 px fit a 1366x768 screen beside the bars and the event list; they
    // grow with the window (the plot's own minimum, 140 px a row, would make it taller).
    const int count = plotCount(view_);
    plot_->setMinimumHeight((count + 1) / 2 * 88);
    for (int i = 0; i < count; ++i) {
        setUpSessionPlot(plot_->addCanvas(), static_cast<SessionPlot>(i), pointers_, delta_, view_);
    }
    if (stopped_) markStopped();  // a view chosen after the e-stop
    plot_->setWholeSession(whole_->isChecked());
}

void SessionPlots::markStopped() {
    // Only the view's plots exist: the therapist's has none of the controller's state.
    for (int p = 0; p < plot_->canvasCount(); ++p) {
        if (!showsControllerState(static_cast<SessionPlot>(p))) continue;
        PlotCanvas& c = plot_->canvas(p);
        c.setTitle(stoppedTitle(c.title()));
    }
}

void SessionPlots::begin(double delta) {
    delta_ = delta;
    clear();
}

void SessionPlots::clear() {
    stopped_ = false;
    for (SeriesData& d : channels_) d.clear();  // keeps the memory the last session used
    build();
    plot_->update();
}

bool SessionPlots::isEmpty() const {
    return std::all_of(channels_.begin(), channels_.end(),
                       [](const SeriesData& d) { return d.empty(); });
}

void SessionPlots::append(const TelemetrySample& x) {
    if ((x.flags & kFlagSafeState) != 0u && !stopped_) {
        stopped_ = true;
        markStopped();
    }
    const report::ChannelValues values = report::channelValues(x);
    for (std::size_t c = 0; c < values.size(); ++c) {
        // The controller's own state: unknown once it stopped, not zero.
        if (stopped_ && report::controllerState(static_cast<report::SessionChannel>(c))) continue;
        channels_[c].append(x.t, values[c]);
    }
}

void SessionPlots::repaintPlots() { plot_->update(); }

void SessionPlots::setView(PlotView view) {
    if (view == view_) return;
    view_ = view;
    build();
    plot_->update();
}

}  // namespace exo::ui
