#pragma once
// The session's live plots, the paper's figures: desired against measured angle per
// joint, tracking error, torques u / u_NN / u_SM per joint, ||s|| against delta,
// ||W_hat||, theta_hat (or the parameter estimates). Fed on the GUI thread from the
// LiveFeed drain; painted by the page's ~30 Hz timer; a scrolling 10 s window or the
// whole session.
#include <array>
#include <memory>

#include <QString>
#include <QWidget>

#include "core/runtime/session_types.h"
#include "ui/plot/series_data.h"

class QCheckBox;
class QVBoxLayout;

namespace exo::ui {

class PlotWidget;

class SessionPlots : public QWidget {
    Q_OBJECT
  public:
    explicit SessionPlots(QWidget* parent = nullptr);
    ~SessionPlots() override;

    // Clears every channel for a new session of `controller_kind`, ||s|| against `delta`.
    void begin(const QString& controller_kind, double delta);
    void clear();          // empty plots, as before any session
    bool isEmpty() const;  // no channel holds a sample
    void append(const TelemetrySample& sample);
    void repaintPlots();

    PlotWidget* plotWidget() const { return plot_; }

  private:
    struct Channels;
    void build();
    void addParameterSeries(int count);

    QVBoxLayout* layout_ = nullptr;
    QCheckBox* whole_ = nullptr;
    PlotWidget* plot_ = nullptr;
    std::unique_ptr<Channels> ch_;
    QString controller_kind_ = QStringLiteral("nn-itsm");
    double delta_ = 0.2;
    int parameters_shown_ = 0;
};

}  // namespace exo::ui
