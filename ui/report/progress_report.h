#pragma once
// A subject's progress report (PDF, A4): the subject, a table of their sessions (oldest
// first, warm-started ones tinted and named with the session they started from) and trend
// plots over the sessions: RMS tracking error after 10 s per joint, the time to the
// sliding surface, the peak torque per joint; warm-started sessions are filled points.
#include <array>

#include <QRectF>
#include <QString>

#include "services/report/progress_report_data.h"
#include "ui/report/impedance_trend_plot.h"

namespace exo::ui {

struct ProgressReportLayout {
    static constexpr int kTrends = 3;
    int pages = 0;
    int trends_page = 0;                         // 1-based
    std::array<QRectF, kTrends> trend_frames{};  // device units at ReportDocument::kResolution
    int impedance_page = 0;                      // 1-based; the joint impedance's trends
    ImpedanceTrendGeometry impedance{};          // device units, as trend_frames
};

// Writes the report to `path` (nothing is left there on failure). Throws
// std::runtime_error naming the path when it cannot be written.
ProgressReportLayout writeProgressReport(const report::ProgressReportData& data,
                                         const QString& path);

}  // namespace exo::ui
