#include "app/cli/rescue_lines.h"

#include <fmt/format.h>

#include "core/model/plant_params.h"
#include "services/records/pending_rescues.h"

namespace exo::cli {

void printRescueImport(const std::string& rescue_path, const db::RescueImport& r,
                       const std::string& database_path) {
    if (r.closed_in_place) {
        fmt::print("{}: session {} of subject {} ({}) closed in {} from the rescue file: {}\n",
                   rescue_path, r.session_id, r.subject_code, r.exercise_name, database_path,
                   r.status);
    } else {
        fmt::print("{}: session {} of subject {} ({}{}) imported into {} as session {}: {}\n",
                   rescue_path, r.lost_session_id, r.subject_code, r.exercise_name,
                   r.exercise_created ? ", exercise created" : "", database_path, r.session_id,
                   r.status);
    }
    if (r.subject_created)
        fmt::print("  subject {} created from the rescue file\n", r.subject_code);
    if (r.closed_in_place) {
        fmt::print("  {} samples in {} chunks, {} events added after the log the server kept\n",
                   r.samples, r.chunks, r.events);
    } else {
        fmt::print("  {} samples in {} chunks, {} events\n", r.samples, r.chunks, r.events);
    }
    if (r.weights_version) {
        fmt::print("  learned weights stored as version {}\n", *r.weights_version);
    } else if (!r.weights_refused.empty()) {
        fmt::print("  learned weights not stored: {}\n", r.weights_refused);
    }
}

int importPendingRescuesSaying(db::Database& database, const accounts::Actor& actor) {
    int failed = 0;
    for (const records::PendingImport& p : records::importPendingRescues(
             database.connection(), accounts::auditUser(actor), PlantParams{}.limits)) {
        if (p.imported) printRescueImport(p.path, *p.imported, database.path());
        if (!p.moved_to.empty()) fmt::print("  the file is now {}\n", p.moved_to);
        if (!p.error.empty()) {
            ++failed;
            fmt::print("{}: not imported: {}\n", p.path, p.error);
        }
    }
    return failed;
}

}  // namespace exo::cli
