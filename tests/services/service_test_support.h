#pragma once
// Runs a session the way `simulate` does (services::runSession, free-running) and keeps
// what the tests look at.
#include <optional>
#include <vector>

#include "core/config/controller_factory.h"
#include "core/model/plant_params.h"
#include "db/database.h"
#include "db/subject_repository.h"
#include "services/session/run_request.h"
#include "services/session/session_service.h"
#include "services/session/stored_run.h"

namespace exo::test {

// Keeps every sample and event a session publishes.
class CollectingListener final : public services::SessionListener {
  public:
    void onSample(const TelemetrySample& s) override { samples.push_back(s); }
    void onEvent(const SessionEvent& e) override { events.push_back(e); }
    std::vector<TelemetrySample> samples;
    std::vector<SessionEvent> events;
};

inline services::SessionReport simulate(const services::ResolvedRun& run, Controller& controller,
                                        services::SessionOptions options = {},
                                        services::SessionListener* listener = nullptr) {
    options.command = "test";
    services::SessionControl control;
    return services::runSession(run, controller, options, control, listener);
}

// Seed 000's step start unless `approach` says otherwise: the protocol's figures are
// measured from it (sessions start with the approach by default).
inline services::ResolvedRun resolve(const char* subject, double duration = 40.0,
                                     std::optional<bool> approach = false) {
    services::RunRequest request;
    request.subject = subject;
    request.duration = duration;
    request.approach = approach;
    return services::resolveRun(request);
}

// Stores subject P-0001 (72 kg, 1.69 m) in `database` and resolves its run of the stored
// "paper" exercise, `duration` s long, as the GUI and `session run` do.
inline services::StoredRun storeSubjectAndResolve(db::Database& database, double duration) {
    db::Subject subject;
    subject.code = "P-0001";
    subject.birth_year = 1970;
    subject.body_mass_kg = 72.0;
    subject.height_m = 1.69;
    db::SubjectRepository(database.connection()).add(subject, PlantParams{}.limits);
    services::RunRequest base;
    base.duration = duration;
    return services::resolveStoredRun(database, "P-0001", "paper", base);
}

}  // namespace exo::test
