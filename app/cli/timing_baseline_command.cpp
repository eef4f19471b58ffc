// `timing-baseline`: the bare loop that only sleeps to the same absolute deadlines as
// a session, so a session's wake-up latency can be compared with what the machine
// gives an empty loop.
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "core/runtime/loop_pacer.h"
#include "core/runtime/realtime_setup.h"
#include "core/runtime/timing_stats.h"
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
    RealtimeSetup setup = setUpRealtimeThread(o.priority);
    // Same placement as a session's thread, for a like-for-like comparison.
    const int cpu = pinToLastCpu();
    setup.message += cpu >= 0 ? fmt::format("; pinned to CPU {}", cpu) : "; not pinned";
    LoopPacer pacer(o.period, true, o.wake_spin_us * 1e-6);
    TimingStats latency, period;
    std::uint64_t overruns = 0;
    const auto cycles = static_cast<std::uint64_t>(o.duration / o.period);
    pacer.start();
    double last = 0.0;
    for (std::uint64_t k = 0; k < cycles; ++k) {
        const WakeUp w = pacer.waitNextCycle();
        latency.add((w.woke - w.deadline) * 1e6);
        if (k > 0) period.add((w.woke - last) * 1e6);
        last = w.woke;
        if (w.overrun) overruns += static_cast<std::uint64_t>(1 + w.skipped);
    }
    const TimingFigures l = latency.figures();
    const TimingFigures p = period.figures();
    fmt::print(
        "bare loop, {} cycles of {:.0f} us ({}): wake-up latency mean {:.1f} us, p99 {:.1f} "
        "us, max {:.1f} us; period p99 {:.1f} us, max {:.1f} us; overruns {}\n",
        cycles, o.period * 1e6, setup.message, l.mean, l.p99, l.max, p.p99, p.max, overruns);
    if (!o.json_path.empty()) {
        nlohmann::json j;
        j["command"] = "timing-baseline";
        j["realtime_setup"] = setup.message;
        j["cycles"] = cycles;
        j["timing"] = {{"period_us", timingJson(p)},
                       {"wakeup_latency_us", timingJson(l)},
                       {"overruns", overruns}};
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
