// `station check`: the station checked before the patient (services/station/station_check.h):
// the bare loop's timing, the real-time set-up, the CAN interface and the drives. What it
// finds is said in plain words with the figures; a session may still start (exit status 0).
// The result is kept per station with its date in the database (--db, or the default file).
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "core/runtime/log_setup.h"
#include "services/session/session_json.h"
#include "services/station/station_check.h"
#include "services/station/station_check_record.h"

namespace exo::cli {
namespace {

struct StationOptions {
    services::StationCheckOptions check;
    std::string json_path;
    std::string db;
    std::string inject;
};

std::string canLine(const services::CanCheck& c) {
    std::string line = c.backend;
    if (c.emulated) {
        line += fmt::format(": the emulated bench, its wire at {} bit/s", c.configured_bitrate);
    } else if (c.link) {
        const hal::CanLinkInfo& l = *c.link;
        line += fmt::format(": {}{}, {}", l.kind.empty() ? "?" : l.kind, l.up ? ", up" : ", down",
                            l.operstate.empty() ? "?" : l.operstate);
        line += l.bitrate ? fmt::format(", {} bit/s", *l.bitrate)
                          : std::string(", no bitrate reported");
        if (l.can_state) line += ", " + *l.can_state;
    }
    for (const services::DrivePresence& d : c.drives) {
        line += fmt::format("; {} drive (node {}): {}", kJointNames[d.joint], d.node,
                            d.present ? fmt::format("present, serial 0x{:08X}", d.serial_number)
                                      : std::string("not asked or no answer"));
    }
    return line;
}

void print(const services::StationCheckResult& r) {
    fmt::print("station check of '{}' ({:.1f} s bare loop)\n", r.station, r.duration_s);
    fmt::print(
        "  timing: wake-up latency p99 {:.1f} us, max {:.1f} us; longest gap {:.1f} ms: {}\n",
        r.wakeupP99Us(), r.loop.wakeup_latency_us.max, r.longestGapMs(),
        r.timingOk() ? "ok" : "NOT ok");
    fmt::print("  {}\n", r.loop.setup.text());
    if (r.can) fmt::print("  CAN: {}\n", canLine(*r.can));
    if (r.findings.empty()) {
        fmt::print("nothing found: the station is ready for a session\n");
        return;
    }
    fmt::print("found (a session may still start):\n");
    for (const services::Finding& f : r.findings) fmt::print("  - {}\n", services::findingText(f));
}

void runCheck(StationOptions& o) {
    setUpLogging(false);
    if (!o.inject.empty()) services::parseStationInjection(o.inject, o.check);
    services::checkStationOptions(o.check);        // bad input said before anything is opened
    OpenedDatabase opened = openDatabaseAs(o.db);  // the login first, not after 10 s
    const services::StationCheckResult r = services::runStationCheck(o.check);
    print(r);
    if (!o.json_path.empty()) services::writeJsonFile(o.json_path, r.toJson());
    const std::int64_t id =
        services::storeStationCheck(opened.database.connection(), r, opened.actor.user_id);
    fmt::print("station check {} kept for station '{}' in {}\n", id, r.station,
               opened.database.path());
}

}  // namespace

void addStationCommand(CLI::App& app) {
    auto o = std::make_shared<StationOptions>();
    CLI::App* station =
        app.add_subcommand("station", "this station, checked before the patient is strapped in");
    station->require_subcommand(1);
    CLI::App* check = station->add_subcommand(
        "check",
        "a bare-loop check of the machine's timing (as timing-baseline), the real-time set-up "
        "and, with --backend, the CAN interface and the drives; a session may still start");
    check->add_option("--duration", o->check.duration, "seconds of the bare loop")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    check->add_option("--backend", o->check.backend,
                      "can:IFACE (e.g. can:can0) or can-emulated: the interface and the drives");
    check->add_option("--drives", o->check.drives_path, "FILE.yaml: the drives");
    check->add_option("--config", o->check.config_path,
                      "FILE.yaml: the safety limits and the priority the sessions use");
    check->add_option("--json", o->json_path, "FILE: the result as JSON");
    check->add_option("--inject", o->inject,
                      "stall:MS@S: hold the loop MS ms at S s into the check (for testing)");
    addDbOption(*check, o->db);
    check->callback([o] { runCheck(*o); });
}

}  // namespace exo::cli
