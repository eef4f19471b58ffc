// Accounts and the audit trail: the time a login takes at the chosen Argon2id cost
// (kLoginCost; the aim is 100-300 ms), the same for an unknown user name (the decoy hash
// must cost the same), and the audit trail's cost per event: time to append, and bytes in
// the file (page growth over many events of a realistic mix, after a checkpoint).
//   build/tests/bench/exorehab_accounts_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/database.h"
#include "services/accounts/account_service.h"

namespace {

using namespace exo;

struct BenchFile {
    std::filesystem::path dir;
    std::string path;
    BenchFile() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "exorehab-bench-XXXXXX").string();
        dir = ::mkdtemp(pattern.data());
        path = (dir / "bench.sqlite").string();
    }
    ~BenchFile() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

const std::string kPassword = "a passphrase of 25 chars";

void BM_PasswordHash(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(accounts::hashPassword(kPassword));
}
BENCHMARK(BM_PasswordHash)->Unit(benchmark::kMillisecond);

// A whole login as the GUI and the CLI do it: the row read, Argon2id, the trail's row.
void login(benchmark::State& state, const std::string& user, const std::string& password,
           accounts::LoginOutcome expected) {
    BenchFile file;
    db::Database database(file.path);
    accounts::AccountService service(database.connection());
    service.createFirstAdmin("root", "", kPassword);
    for (auto _ : state) {
        const auto r = service.login(user, password);
        if (r.outcome != expected) state.SkipWithError(r.message.c_str());
        // Keep the account unlocked between wrong attempts.
        if (r.outcome == accounts::LoginOutcome::WrongPassword) {
            state.PauseTiming();
            (void)service.login("root", kPassword);
            state.ResumeTiming();
        }
    }
}

void BM_Login(benchmark::State& state) {
    login(state, "root", kPassword, accounts::LoginOutcome::Ok);
}
BENCHMARK(BM_Login)->Unit(benchmark::kMillisecond);

void BM_LoginWrongPassword(benchmark::State& state) {
    login(state, "root", "not the passphrase", accounts::LoginOutcome::WrongPassword);
}
BENCHMARK(BM_LoginWrongPassword)->Unit(benchmark::kMillisecond);

void BM_LoginUnknownUser(benchmark::State& state) {
    login(state, "nobody", kPassword, accounts::LoginOutcome::UnknownUser);
}
BENCHMARK(BM_LoginUnknownUser)->Unit(benchmark::kMillisecond);

// Rows like a day's: an edit with old and new values, a session's start and a command, a login.
db::AuditRecord eventOfKind(std::int64_t i) {
    db::AuditRecord r =
        db::auditRecord(db::AuditUser{db::kBeforeAccountsUserId, "anna.berg"},
                        db::audit_action::kLogin, db::audit_object::kAccount, "anna.berg");
    switch (i % 4) {
        case 0:
            r.action = db::audit_action::kSubjectEdit;
            r.object_type = db::audit_object::kSubject;
            r.object_id = r.subject_code.emplace("P-0042");
            r.changes = R"({"rom_elbow":{"new":[0.1,1.9],"old":[0.0,2.0]}})";
            break;
        case 1:
            r.action = db::audit_action::kSessionStart;
            r.object_type = db::audit_object::kSession;
            r.object_id = std::to_string(i);
            r.subject_code = "P-0042";
            r.changes =
                R"({"backend":"sim","controller":"nn-itsm","exercise":"paper","initial_weights_id":12})";
            break;
        case 2:
            r.action = db::audit_action::kSessionPause;
            r.object_type = db::audit_object::kSession;
            r.object_id = std::to_string(i);
            r.subject_code = "P-0042";
            r.changes = R"({"event":"state_changed","t":12.345})";
            break;
        default:
            r.changes = R"({"via":"gui"})";
            break;
    }
    return r;
}

void BM_AuditAppend(benchmark::State& state) {
    BenchFile file;
    db::Database database(file.path);
    db::Connection& c = database.connection();
    const auto bytes = [&c] {
        c.exec("PRAGMA wal_checkpoint(TRUNCATE)");
        return c.queryInt("PRAGMA page_count") * c.queryInt("PRAGMA page_size");
    };
    const std::int64_t before = bytes();
    std::int64_t n = 0;
    for (auto _ : state) db::audit::append(c, eventOfKind(n++));
    state.counters["bytes_per_event"] =
        static_cast<double>(bytes() - before) / static_cast<double>(n);
    state.counters["events"] = static_cast<double>(n);
}
BENCHMARK(BM_AuditAppend)->Unit(benchmark::kMicrosecond);

// Bytes per event over a fixed 20,000 events (a year of a busy station's edits and
// sessions is of that order): the page growth, independent of how long the timing ran.
void BM_AuditBytesPerEvent(benchmark::State& state) {
    for (auto _ : state) {
        BenchFile file;
        db::Database database(file.path);
        db::Connection& c = database.connection();
        c.exec("PRAGMA wal_checkpoint(TRUNCATE)");
        const std::int64_t before = c.queryInt("PRAGMA page_count");
        constexpr std::int64_t kEvents = 20000;
        c.exec("BEGIN");
        for (std::int64_t i = 0; i < kEvents; ++i) db::audit::append(c, eventOfKind(i));
        c.exec("COMMIT");
        c.exec("PRAGMA wal_checkpoint(TRUNCATE)");
        const std::int64_t pages = c.queryInt("PRAGMA page_count") - before;
        state.counters["bytes_per_event"] =
            static_cast<double>(pages * c.queryInt("PRAGMA page_size")) / kEvents;
        state.counters["events"] = kEvents;
    }
}
BENCHMARK(BM_AuditBytesPerEvent)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
