#include "services/report/session_report_data.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "services/impedance/session_impedance.h"

namespace exo::report {
namespace {

// Four significant digits for numbers (0.5555555555555556 -> 0.5556), the text otherwise.
std::string scalarText(const YAML::Node& node) {
    const std::string text = node.as<std::string>();
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return fmt::format("{:.4g}", v);
    } catch (const std::exception&) {
    }
    return text;
}

std::string inlineText(const YAML::Node& node) {
    if (node.IsScalar()) return scalarText(node);
    std::string out;
    if (node.IsSequence()) {
        for (const auto& item : node) out += (out.empty() ? "" : ", ") + inlineText(item);
        return "[" + out + "]";
    }
    if (node.IsMap()) {
        for (const auto& kv : node) {
            out += (out.empty() ? "" : ", ") + kv.first.as<std::string>() + ": " +
                   inlineText(kv.second);
        }
        return "{" + out + "}";
    }
    return "";
}

void flatten(const YAML::Node& map, const std::string& prefix, ParameterList& out,
             const std::vector<std::string>& skip = {}) {
    if (!map || !map.IsMap()) return;
    for (const auto& kv : map) {
        const std::string key = kv.first.as<std::string>();
        if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
        out.emplace_back(prefix + key, inlineText(kv.second));
    }
}

nlohmann::json parsedObject(const std::optional<std::string>& text) {
    if (!text) return nlohmann::json::object();
    auto j = nlohmann::json::parse(*text, nullptr, false);
    return j.is_object() ? j : nlohmann::json::object();
}

}  // namespace

ParameterList exerciseParameters(const std::string& yaml) {
    ParameterList out;
    try {
        const YAML::Node root = YAML::Load(yaml);
        flatten(root["exercise"], "", out, {"name"});
        if (root["ramp_in"]) out.emplace_back("ramp_in", inlineText(root["ramp_in"]));
    } catch (const std::exception&) {
        out.clear();
    }
    return out;
}

ParameterList controllerGains(const std::string& yaml, const std::string& kind) {
    ParameterList out;
    try {
        const YAML::Node root = YAML::Load(yaml);
        const YAML::Node config = YAML::Load(root["config"].as<std::string>(""));
        const YAML::Node controller = config["controller"];
        if (!controller || !controller.IsMap()) return out;
        // A missing key gives an invalid node: test it before asking its type.
        if (const YAML::Node own = controller[kind]; own && own.IsMap()) {
            flatten(own, "", out);
        } else {
            // NN-ITSM's gains sit at the top; the other kinds have their own maps.
            flatten(controller, "", out,
                    {"kind", "berghuis", "berghuis-known", "slotine-li", "pd"});
        }
    } catch (const std::exception&) {
        out.clear();
    }
    return out;
}

SessionReportData loadSessionReportData(db::Database& database, std::int64_t session_id) {
    db::Connection& c = database.connection();
    auto session = db::SessionRepository(c).find(session_id);
    if (!session) {
        throw std::invalid_argument(fmt::format(
            "no session with id {} (see `exorehab-cli session list` for the ids)", session_id));
    }
    SessionReportData d;
    d.session = std::move(*session);
    d.subject = db::SubjectRepository(c).findByCode(d.session.subject_code);
    if (d.session.initial_weights_id && d.subject) {
        for (auto& w : db::WeightsRepository(c).list(d.subject->id)) {
            if (w.id == *d.session.initial_weights_id) d.initial_weights = std::move(w);
        }
    }
    const db::TelemetryLogReader log(c);
    d.events = log.events(session_id);
    d.metrics = parsedObject(d.session.metrics_json);
    d.timing = parsedObject(d.session.timing_json);
    d.exercise_parameters = exerciseParameters(d.session.exercise_snapshot);
    d.controller_gains = controllerGains(d.session.config_snapshot, d.session.controller_kind);
    // The dead zone: as the metrics used it, else as the controller was configured.
    if (const auto it = d.metrics.find("delta"); it != d.metrics.end() && it->is_number()) {
        d.delta = it->get<double>();
    } else {
        for (const auto& [name, value] : d.controller_gains) {
            if (name != "delta") continue;
            try {
                d.delta = std::stod(value);
            } catch (const std::exception&) {
            }
        }
    }
    try {
        d.log = digestSessionLog(c, session_id, d.delta);
    } catch (const std::exception& e) {
        // A damaged log still gets its report: what the row holds, and why no plots.
        d.log_error = e.what();
        d.log = {};
    }
    // An assessment's page: its log fitted again, for the torques the fit explains.
    if (d.session.kind == db::SessionKind::Assessment)
        d.impedance = services::loadSessionImpedance(database, session_id);
    d.audit_head = db::audit::currentHead(c);
    return d;
}

}  // namespace exo::report
