// Whole sessions through the supervised loop, free-running, as `simulate` runs them.
#include <benchmark/benchmark.h>

#include "core/config/controller_factory.h"
#include "services/session/session_service.h"

namespace exo {
namespace {

services::SessionReport simulate(const services::ResolvedRun& run) {
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "bench";
    services::SessionControl control;
    return services::runSession(run, *controller, options, control);
}

// The whole protocol for subject 2: 40 s of exercise (then the return to rest) per
// iteration; realtime_factor counts the exercise's 40 s.
void BM_Simulate40s(benchmark::State& state) {
    services::RunRequest request;
    request.subject = "s2";
    const services::ResolvedRun run = services::resolveRun(request);
    for (auto _ : state) benchmark::DoNotOptimize(simulate(run).loop.cycles);
    state.counters["realtime_factor"] = benchmark::Counter(
        40.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Simulate40s)->Unit(benchmark::kMillisecond)->UseRealTime();

// Seed 001's 6 s study with Berghuis and velocity noise, per iteration.
void BM_PayloadStudy6s(benchmark::State& state) {
    services::RunRequest request;
    request.plant = "payload-arm";
    request.controller = "berghuis";
    request.velocity_noise = 0.05;
    const services::ResolvedRun run = services::resolveRun(request);
    for (auto _ : state) benchmark::DoNotOptimize(simulate(run).loop.cycles);
}
BENCHMARK(BM_PayloadStudy6s)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace exo
