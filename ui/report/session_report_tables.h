#pragma once
// The text tables of a session's report, built from its data: who, what ran and how it
// ended, the metrics per joint, the sliding surface and the adaptation, the parameters,
// the timing, every event. Translated through the SessionReport context.
#include <QString>

#include "services/report/session_report_data.h"
#include "ui/report/text_table.h"

namespace exo::ui::session_tables {

TextTable subject(const report::SessionReportData& d);
TextTable session(const report::SessionReportData& d);
TextTable metrics(const report::SessionReportData& d);
TextTable adaptation(const report::SessionReportData& d);
TextTable parameters(const report::ParameterList& list, const QString& empty_text);
TextTable timing(const report::SessionReportData& d);
TextTable events(const report::SessionReportData& d);
// The rows events() shows: a run of stall warnings is one, internal steps none.
int eventRowCount(const report::SessionReportData& d);
// Empty for a completed session; else what happened and what the report holds.
QString statusNotice(const report::SessionReportData& d);

}  // namespace exo::ui::session_tables
