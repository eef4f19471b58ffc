// `timing-baseline`: the bare loop that only sleeps to the same absolute deadlines as
// a session (core/runtime/bare_loop.h, the station check's too), so a session's wake-up
// latency can be compared with what the machine gives an empty loop.
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "core/runtime/bare_loop.h"
#include "services/session/session_json.h"

namespace exo::cli {
namespace {

struct BaselineOptions {
    double duration = 60.0;
    double period = 0.001;
    double wake_spin_us = 0.0;
    int priority = 80;
    std::string json_path;
};

nlohmann::json timingJson(const TimingFigures& f) {
    return {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}};
}

void runBaseline(const BaselineOptions& o) {
    BareLoopOptions bare;
    bare.duration = o.duration;
    bare.period = o.period;
    bare.wake_spin_us = o.wake_spin_us;
    bare.priority = o.priority;
    const BareLoopResult r = runBareLoop(bare);  // the station check's loop, one copy
    const TimingFigures& l = r.wakeup_latency_us;
    const TimingFigures& p = r.period_us;
    fmt::print(
        "bare loop, {} cycles of {:.0f} us ({}): wake-up latency mean {:.1f} us, p99 {:.1f} "
        "us, max {:.1f} us; period p99 {:.1f} us, max {:.1f} us; overruns {}\n",
        r.cycles, o.period * 1e6, r.setup.text(), l.mean, l.p99, l.max, p.p99, p.max, r.overruns);
    if (!o.json_path.empty()) {
        nlohmann::json j;
        j["command"] = "timing-baseline";
        j["realtime_setup"] = r.setup.text();
        j["cycles"] = r.cycles;
        j["timing"] = {{"period_us", timingJson(p)},
                       {"wakeup_latency_us", timingJson(l)},
                       {"overruns", r.overruns},
                       {"longest_gap_ms", r.gaps.longest_gap_s * 1e3}};
        services::writeJsonFile(o.json_path, j);
    }
}

}  // namespace

void addTimingBaselineCommand(CLI::App& app) {
    auto options = std::make_shared<BaselineOptions>();
    CLI::App* cmd = app.add_subcommand(
        "timing-baseline", "the bare loop sleeping to absolute deadlines: the machine's latency");
    cmd->add_option("--duration", options->duration, "seconds")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--json", options->json_path, "write the figures to FILE");
    cmd->add_option("--wake-spin-us", options->wake_spin_us,
                    "US: sleep until this long before each deadline, then spin (session."
                    "wake_spin_us)")
        ->check(CLI::Range(0.0, 999.0));
    cmd->callback([options] { runBaseline(*options); });
}

}  // namespace exo::cli
