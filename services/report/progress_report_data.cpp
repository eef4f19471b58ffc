#include "services/report/progress_report_data.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "db/weights_repository.h"

namespace exo::report {

int ProgressReportData::warmStartedCount() const {
    return static_cast<int>(std::count_if(sessions.begin(), sessions.end(),
                                          [](const ProgressSession& s) { return s.warm_started; }));
}

ProgressReportData loadProgressReportData(db::Database& database, const std::string& code) {
    db::Connection& c = database.connection();
    auto subject = db::SubjectRepository(c).findByCode(code);
    if (!subject) {
        throw std::invalid_argument(fmt::format(
            "no subject with code '{}' (see `exorehab-cli subject list` for the codes)", code));
    }
    ProgressReportData d;
    d.subject = std::move(*subject);
    std::map<std::int64_t, db::WeightsRecord> weights;
    for (auto& w : db::WeightsRepository(c).list(d.subject.id)) weights.emplace(w.id, std::move(w));
    for (auto& r : db::SessionRepository(c).list()) {
        if (r.subject_id != d.subject.id) continue;
        ProgressSession s;
        if (r.metrics_json) {
            auto j = nlohmann::json::parse(*r.metrics_json, nullptr, false);
            if (j.is_object()) s.metrics = std::move(j);
        }
        s.warm_started = r.initial_weights_id.has_value();
        if (r.initial_weights_id) {
            if (const auto it = weights.find(*r.initial_weights_id); it != weights.end()) {
                s.weights_version = it->second.version;
                s.weights_from = it->second.session_id;
            }
        }
        s.session = std::move(r);
        d.sessions.push_back(std::move(s));
    }
    std::sort(d.sessions.begin(), d.sessions.end(),
              [](const ProgressSession& a, const ProgressSession& b) {
                  return a.session.id < b.session.id;
              });
    d.impedance = loadImpedanceTrend(database, d.subject.id);
    return d;
}

}  // namespace exo::report
