#pragma once
// The Subjects page's view of a subject's joint impedance: a line saying what there is
// (assessments, ordinary sessions, where the MDC band comes from, or that there is no
// assessment yet) and the six trends of ui/report/impedance_trend_plot.h (stiffness,
// damping, reflex gain per joint, each point with its interval, the MDC as a band). Read
// through the database worker; refreshed when a session of the subject ends.
#include <cstdint>

#include <QWidget>

#include "services/report/impedance_trend.h"
#include "ui/app/common/app_context.h"
#include "ui/report/impedance_trend_plot.h"

class QLabel;

namespace exo::ui {

// The plots themselves (painted with the reports' code); the last geometry stays for tests.
class ImpedanceTrendView : public QWidget {
    Q_OBJECT
  public:
    explicit ImpedanceTrendView(QWidget* parent = nullptr);
    void setTrend(report::ImpedanceTrend trend);
    const report::ImpedanceTrend& trend() const { return trend_; }
    const ImpedanceTrendGeometry& lastGeometry() const { return geometry_; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    report::ImpedanceTrend trend_;
    ImpedanceTrendGeometry geometry_{};
};

class ImpedanceTrendPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ImpedanceTrendPanel(AppContext& context, QWidget* parent = nullptr);

    // Shows `subject_id`'s trend (0: none selected).
    void showSubject(std::int64_t subject_id);
    ImpedanceTrendView* view() const { return view_; }

  signals:
    void trendShown(qint64 subject_id);

  private:
    void reload();

    AppContext& context_;
    std::int64_t subject_ = 0;
    QLabel* summary_ = nullptr;
    ImpedanceTrendView* view_ = nullptr;
};

}  // namespace exo::ui
