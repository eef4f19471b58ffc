// A day at the station through the shared services, as the CLI and the GUI drive them:
// accounts, subjects and an exercise added and edited, sessions run (paused and resumed,
// stopped, e-stopped), reusing and saving weights, a note, every export. Afterwards the
// chain verifies, each session names its therapist, and no password or hash appears in
// what was exported or in the trail.
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "core/config/controller_factory.h"
#include "db/account_repository.h"
#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "services/accounts/account_service.h"
#include "services/records/exercise_records.h"
#include "services/records/session_records.h"
#include "services/records/subject_records.h"
#include "services/session/session_service.h"
#include "services/session/stored_run.h"

namespace exo {
namespace {

namespace action = db::audit_action;

// Sends the therapist's commands at set times of the exercise (from the recorder thread,
// as a GUI button would from its own).
class CommandsAt final : public services::SessionListener {
  public:
    enum class Plan { PauseThenResume, Stop, EmergencyStop };
    CommandsAt(services::SessionControl& control, Plan plan) : control_(control), plan_(plan) {}
    void onSample(const TelemetrySample& s) override {
        if (s.t < 0.3) return;
        if (plan_ == Plan::Stop && !sent_) sent_ = control_.stop();
        if (plan_ == Plan::EmergencyStop && !sent_) sent_ = control_.emergencyStop();
        if (plan_ == Plan::PauseThenResume) {
            if (!sent_) sent_ = control_.pause();
            if (sent_ && !resumed_ && s.state == SessionState::Paused) resumed_ = control_.resume();
        }
    }
    void onEvent(const SessionEvent&) override {}

  private:
    services::SessionControl& control_;
    Plan plan_;
    bool sent_ = false;
    bool resumed_ = false;
};

std::string fileText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// verifies: RC-34
TEST(AuditedDay, TheChainHoldsAndNamesEveryoneAfterADayOfUse) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("exorehab-audited-day-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        db::Database database((dir / "day.sqlite").string());
        db::Connection& c = database.connection();
        accounts::AccountService service(c, {}, accounts::kTestCost);
        const std::string admin_password = "admin passphrase 7731";
        const std::string anna_password = "anna passphrase 5521";
        const accounts::Actor admin =
            service.createFirstAdmin("root", "Head of unit", admin_password);
        service.addAccount(admin, "anna", "Anna Berg", accounts::Role::Therapist, anna_password);
        const auto login = service.login("anna", anna_password);
        ASSERT_TRUE(login.ok()) << login.message;
        const accounts::Actor anna = *login.actor;

        records::SubjectRecords subjects(c, anna);
        db::Subject s;
        s.code = "P-0001";
        s.birth_year = 1970;
        s.body_mass_kg = 72.0;
        s.height_m = 1.69;
        subjects.add(s, PlantParams{}.limits);
        s.notes = "left shoulder stiff";
        s.rom[1] = db::RangeOfMotion{0.0, 2.0};
        subjects.update(s, PlantParams{}.limits);
        db::ExerciseRecord slow = db::ExerciseRepository(c).getByName("paper");
        slow.id = 0;
        slow.is_preset = false;
        slow.exercise.name = "paper-slow";
        slow.exercise.joints[0].omega = 0.2;
        records::ExerciseRecords(c, anna).add(slow, PlantParams{}.limits);

        services::RunRequest base;
        base.duration = 1.5;
        services::StoredRun stored = services::resolveStoredRun(database, "P-0001", "paper", base);
        // A small ring keeps the free-running loop within 64 ms of the listener, so that the
        // commands land in the exercise, as a therapist's would.
        stored.run.config_file.session.telemetry_capacity = 64;
        services::SessionOptions options;
        options.command = "test";
        options.user = accounts::auditUser(anna);
        std::vector<std::int64_t> ids;
        for (const auto plan : {CommandsAt::Plan::PauseThenResume, CommandsAt::Plan::Stop,
                                CommandsAt::Plan::EmergencyStop}) {
            auto controller = makeController(stored.run.config, stored.run.plant);
            services::SessionControl control;
            CommandsAt commands(control, plan);
            const auto r =
                services::runRecordedSession(database, stored, db::WeightsChoice::reuse(true),
                                             *controller, options, control, &commands);
            ids.push_back(r.recorded.session_id);
        }
        records::setSessionNote(c, anna, ids[0], "tolerated well");
        records::exportSessionCsv(database, anna, ids[0], (dir / "s.csv").string());
        records::exportSessionJson(database, anna, ids[0], (dir / "s.json").string());
        records::recordReportExport(c, anna, {ids[0], std::nullopt, (dir / "s.pdf").string()});
        subjects.update(s, PlantParams{}.limits);  // an edit that changes nothing
        records::SubjectRecords(c, admin).setArchived("P-0001", true);
        service.logout(anna);

        const db::AuditVerification v = db::audit::verify(c);
        EXPECT_TRUE(v.ok) << v.problem;
        std::multiset<std::string> actions;
        for (const auto& row : db::audit::list(c)) actions.insert(row.action);
        for (const char* a :
             {action::kAccountCreate,  action::kLogin,          action::kSubjectCreate,
              action::kSubjectEdit,    action::kExerciseCreate, action::kSessionStart,
              action::kSessionPause,   action::kSessionResume,  action::kSessionStop,
              action::kSessionEStop,   action::kSessionAbort,   action::kSessionEnd,
              action::kWeightsSaved,   action::kWeightsReused,  action::kSessionNote,
              action::kExportCsv,      action::kExportJson,     action::kExportPdf,
              action::kSubjectArchive, action::kLogout}) {
            EXPECT_GE(actions.count(a), 1u) << a;
        }
        EXPECT_EQ(actions.count(action::kSessionStart), 3u);
        // Every session row and every session's audit row names anna.
        for (const std::int64_t id : ids) {
            EXPECT_EQ(db::SessionRepository(c).get(id).user_name, "anna");
        }
        for (const auto& row : db::audit::list(c, {"P-0001", std::nullopt, std::nullopt})) {
            if (row.action != action::kSubjectArchive) {
                EXPECT_EQ(row.user_name, "anna");
            }
        }
        // The session's JSON names who ran it.
        const auto summary = nlohmann::json::parse(fileText(dir / "s.json"));
        EXPECT_EQ(summary["therapist"]["user_name"], "anna");
        EXPECT_EQ(summary["therapist"]["display_name"], "Anna Berg");

        // No password, nor any hash, in what was written or recorded.
        std::vector<std::string> secrets = {admin_password, anna_password};
        for (const auto& a : db::AccountRepository(c).list()) secrets.push_back(a.password_hash);
        std::string everything = fileText(dir / "s.csv") + fileText(dir / "s.json");
        for (const auto& row : db::audit::list(c)) everything += row.changes + row.object_id;
        for (const auto& secret : secrets) {
            ASSERT_FALSE(secret.empty());
            EXPECT_EQ(everything.find(secret), std::string::npos);
        }
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exo
