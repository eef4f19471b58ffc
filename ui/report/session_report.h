#pragma once
// A session's PDF report (A4): who, what ran and how it ended, the metrics per joint, the
// sliding surface and the adaptation, the exercise's parameters and the controller's gains,
// the timing of the control loop, the paper's plots (the same code as the History page),
// every event. An aborted or interrupted session is marked as such at the top of page 1.
#include <array>

#include <QRectF>
#include <QString>

#include "services/report/session_report_data.h"
#include "ui/report/session_plot_set.h"

namespace exo::ui {

struct SessionReportLayout {
    int pages = 0;
    std::array<int, CanvasCount> plot_pages{};  // the page (1-based) each plot is on
    // Each plot's frame (its axes' rectangle), in device units at ReportDocument::kResolution.
    std::array<QRectF, CanvasCount> plot_frames{};
    std::array<int, CanvasCount> drawn_points{};  // polyline points of each plot's first series
    int assessment_page = 0;  // an assessment's joint impedance page (1-based); 0: none
    std::array<QRectF, kJoints> torque_frames{};  // its fitted-torque plots, device units
};

// Writes the report to `path` (nothing is left there on failure). Throws
// std::runtime_error naming the path when it cannot be written.
SessionReportLayout writeSessionReport(const report::SessionReportData& data, const QString& path);

}  // namespace exo::ui
