// `subject add|list|show|archive`.
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "db/subject_repository.h"
#include "services/records/subject_records.h"

namespace exo::cli {
namespace {

struct SubjectOptions {
    std::string db;
    db::Subject subject;
    std::string sex;
    std::string dominant_side;
    std::vector<double> rom_shoulder, rom_elbow;
    std::string code;
    bool all = false;
    bool json = false;
    bool unarchive = false;
};

nlohmann::json toJson(const db::Subject& s) {
    nlohmann::json j{{"code", s.code},
                     {"sex", std::string(1, s.sex)},
                     {"birth_year", s.birth_year},
                     {"body_mass_kg", s.body_mass_kg},
                     {"height_m", s.height_m},
                     {"notes", s.notes},
                     {"archived", s.archived},
                     {"created_at", s.created_at},
                     {"updated_at", s.updated_at}};
    j["dominant_side"] = s.dominant_side ? nlohmann::json(*s.dominant_side) : nlohmann::json();
    for (int k = 0; k < kJoints; ++k) {
        j["rom_rad"][kJointNames[k]] =
            s.rom[k] ? nlohmann::json::array({s.rom[k]->min, s.rom[k]->max}) : nlohmann::json();
    }
    return j;
}

void runAdd(SubjectOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    o.subject.sex = o.sex.empty() ? '?' : o.sex[0];
    if (!o.dominant_side.empty()) o.subject.dominant_side = o.dominant_side;
    if (!o.rom_shoulder.empty())
        o.subject.rom[0] = db::RangeOfMotion{o.rom_shoulder[0], o.rom_shoulder[1]};
    if (!o.rom_elbow.empty()) o.subject.rom[1] = db::RangeOfMotion{o.rom_elbow[0], o.rom_elbow[1]};
    records::SubjectRecords(database.connection(), opened.actor)
        .add(o.subject, PlantParams{}.limits);
    fmt::print("subject {} added to {}\n", o.subject.code, database.path());
}

void runList(const SubjectOptions& o) {
    db::Database database = openDatabase(o.db);
    const auto subjects = db::SubjectRepository(database.connection()).list(o.all);
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& s : subjects) j.push_back(toJson(s));
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{:<16} {:>3} {:>5} {:>7} {:>6}  {}\n", "code", "sex", "born", "mass", "height", "");
    for (const auto& s : subjects) {
        fmt::print("{:<16} {:>3} {:>5} {:>5.1f}kg {:>5.2f}m  {}\n", s.code, s.sex, s.birth_year,
                   s.body_mass_kg, s.height_m, s.archived ? "(archived)" : "");
    }
}

void runShow(const SubjectOptions& o) {
    db::Database database = openDatabase(o.db);
    fmt::print("{}\n",
               toJson(db::SubjectRepository(database.connection()).getByCode(o.code)).dump(2));
}

void runArchive(const SubjectOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    records::SubjectRecords(opened.database.connection(), opened.actor)
        .setArchived(o.code, !o.unarchive);
    fmt::print("subject {} {}\n", o.code, o.unarchive ? "unarchived" : "archived");
}

}  // namespace

void addSubjectCommand(CLI::App& app) {
    auto o = std::make_shared<SubjectOptions>();
    CLI::App* subject = app.add_subcommand("subject", "subjects (pseudonymous codes)");
    subject->require_subcommand(1);

    CLI::App* add = subject->add_subcommand("add", "add a subject");
    addDbOption(*add, o->db);
    add->add_option("--code", o->subject.code, "pseudonymous code, unique (letters, digits, - _)")
        ->required();
    add->add_option("--sex", o->sex, "F or M")->required()->check(CLI::IsMember({"F", "M"}));
    add->add_option("--birth-year", o->subject.birth_year, "Y")->required();
    add->add_option("--mass", o->subject.body_mass_kg, "KG, body mass")->required();
    add->add_option("--height", o->subject.height_m, "M, body height")->required();
    add->add_option("--dominant-side", o->dominant_side, "left or right")
        ->check(CLI::IsMember({"left", "right"}));
    add->add_option("--rom-shoulder", o->rom_shoulder, "MIN MAX, rad: range the therapist allows")
        ->expected(2);
    add->add_option("--rom-elbow", o->rom_elbow, "MIN MAX, rad: range the therapist allows")
        ->expected(2);
    add->add_option("--notes", o->subject.notes, "free text (no names)");
    add->callback([o] { runAdd(*o); });

    CLI::App* list = subject->add_subcommand("list", "list subjects");
    addDbOption(*list, o->db);
    list->add_flag("--all", o->all, "include archived subjects");
    list->add_flag("--json", o->json, "as JSON");
    list->callback([o] { runList(*o); });

    CLI::App* show = subject->add_subcommand("show", "one subject, as JSON");
    addDbOption(*show, o->db);
    show->add_option("--code", o->code, "CODE")->required();
    show->callback([o] { runShow(*o); });

    CLI::App* archive =
        subject->add_subcommand("archive", "archive a subject (kept, with its sessions)");
    addDbOption(*archive, o->db);
    archive->add_option("--code", o->code, "CODE")->required();
    archive->add_flag("--undo", o->unarchive, "unarchive instead");
    archive->callback([o] { runArchive(*o); });
}

}  // namespace exo::cli
