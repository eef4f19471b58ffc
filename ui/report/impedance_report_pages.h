#pragma once
// The reports' pages of the patient's joint impedance (issue 21): the progress report's
// trend page (the six trends with their MDC bands, the MDC of each figure) and the session
// report's page of an assessment (per joint the fitted torque against the measured torque,
// the figures table, or why a joint could not be fitted).
#include <array>

#include <QRectF>

#include "services/report/impedance_trend.h"
#include "services/report/session_impedance_data.h"
#include "ui/report/impedance_trend_plot.h"
#include "ui/report/report_flow.h"

namespace exo::ui {

// Adds the trend page's content; its plot grid is the next block (`geometry` gets what was
// painted, in device units, once the flow is painted).
void addImpedanceTrendPage(ReportFlow& flow, const report::ImpedanceTrend& trend,
                           ImpedanceTrendGeometry& geometry);

// Adds the assessment page; its torque plots are the next block (`frames` gets each joint's
// plot frame once painted).
void addAssessmentPage(ReportFlow& flow, const report::SessionImpedanceData& data,
                       std::array<QRectF, kJoints>& frames);

}  // namespace exo::ui
