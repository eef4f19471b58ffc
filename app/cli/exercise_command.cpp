// `exercise add|list`.
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "core/config/exercise_file.h"
#include "db/exercise_repository.h"
#include "services/records/exercise_records.h"

namespace exo::cli {
namespace {

struct ExerciseOptions {
    std::string db;
    std::string name;
    std::string file;
    std::optional<double> ramp_in;  // default: the file's ramp_in (0 when it has none)
    std::string notes;
    bool json = false;
};

void runAdd(const ExerciseOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    db::ExerciseRecord r;
    r.exercise = loadExerciseFile(o.file);
    r.exercise.name = o.name;  // the stored name is --name, whatever the file says
    r.ramp_in_s = o.ramp_in ? *o.ramp_in : r.exercise.ramp_in;
    r.notes = o.notes;
    records::ExerciseRecords(database.connection(), opened.actor).add(r, PlantParams{}.limits);
    fmt::print("exercise {} added to {}\n", o.name, database.path());
}

void runList(const ExerciseOptions& o) {
    db::Database database = openDatabase(o.db);
    const auto all = db::ExerciseRepository(database.connection()).list();
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : all) {
            nlohmann::json e{{"name", r.exercise.name},
                             {"duration_s", r.exercise.duration},
                             {"ramp_in_s", r.ramp_in_s},
                             {"preset", r.is_preset},
                             {"notes", r.notes}};
            for (int k = 0; k < kJoints; ++k) {
                const auto& s = r.exercise.joints[k];
                e[kJointNames[k]] = {{"A", s.A}, {"B", s.B}, {"omega", s.omega}, {"phi", s.phi}};
            }
            j.push_back(e);
        }
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{:<24} {:>8} {:>8}  {}\n", "name", "duration", "ramp-in", "notes");
    for (const auto& r : all) {
        fmt::print("{:<24} {:>7.1f}s {:>7.1f}s  {}{}\n", r.exercise.name, r.exercise.duration,
                   r.ramp_in_s, r.is_preset ? "(preset) " : "", r.notes);
    }
}

}  // namespace

void addExerciseCommand(CLI::App& app) {
    auto o = std::make_shared<ExerciseOptions>();
    CLI::App* exercise =
        app.add_subcommand("exercise", "exercises (the paper's protocol: 'paper')");
    exercise->require_subcommand(1);
    CLI::App* add = exercise->add_subcommand("add", "add an exercise from an exercise YAML file");
    addDbOption(*add, o->db);
    add->add_option("--name", o->name, "NAME, unique")->required();
    add->add_option("--file", o->file, "FILE.yaml (format: core/config/exercise_file.h)")
        ->required();
    add->add_option(
        "--ramp-in", o->ramp_in,
        "S: seconds over which the motion ramps in (default: the file's ramp_in, or 0)");
    add->add_option("--notes", o->notes, "free text");
    add->callback([o] { runAdd(*o); });
    CLI::App* list = exercise->add_subcommand("list", "list exercises");
    addDbOption(*list, o->db);
    list->add_flag("--json", o->json, "as JSON");
    list->callback([o] { runList(*o); });
}

}  // namespace exo::cli
