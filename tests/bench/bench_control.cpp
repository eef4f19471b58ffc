// Speed of the control core. Run:
//   build/tests/bench/exorehab_bench --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true   (one command line)
// Targets (foundation issue): one adapting NN-ITSM step (n = 2, p = 5, RK4) <= 3 us
// median; a 40 s closed-loop simulation >= 300x faster than real time (<= 133 ms).
#include <benchmark/benchmark.h>

#include "core/control/nn_itsm_controller.h"
#include "core/sim/simulator.h"

namespace exo {
namespace {

// Inputs far from the desired trajectory keep ||s|| above delta: every step runs RK4.
void BM_NnItsmStepAdapting(benchmark::State& state) {
    NnItsmParams p;
    NnItsmController controller(p);
    const Exercise exercise = paperProtocol();
    controller.step({0.0, Vec2(0.0, 0.785), Vec2::Zero(), desiredAt(exercise, 0.0)});
    long k = 1;
    bool adapting = true;
    for (auto _ : state) {
        const double t = static_cast<double>(k % 1000) * 0.001;
        const Vec2 dq(-0.8 + 0.1 * std::sin(t), 0.6);
        const ControlOutput out =
            controller.step({t, Vec2(0.0, 0.785), dq, desiredAt(exercise, t)});
        adapting = adapting && out.s_norm >= p.delta;
        benchmark::DoNotOptimize(out);
        if (++k % 1000 == 0) {
            state.PauseTiming();
            controller.clearLearnedState();  // keep the weights in their working range
            controller.reset();
            controller.step({0.0, Vec2(0.0, 0.785), Vec2::Zero(), desiredAt(exercise, 0.0)});
            state.ResumeTiming();
        }
    }
    if (!adapting) state.SkipWithError("the benchmark left the adaptation path");
}
BENCHMARK(BM_NnItsmStepAdapting);

// Inside the dead zone only the output is computed.
void BM_NnItsmStepFrozen(benchmark::State& state) {
    NnItsmController controller(NnItsmParams{});
    const Exercise exercise = paperProtocol();
    long k = 0;
    for (auto _ : state) {
        const double t = static_cast<double>(k++) * 0.001;
        const DesiredState d = desiredAt(exercise, t);
        benchmark::DoNotOptimize(controller.step({t, d.q, d.dq, d}));
    }
}
BENCHMARK(BM_NnItsmStepFrozen);

void BM_PlantStep(benchmark::State& state) {
    Simulator sim(PlantParams{}, parseSubject("s2"), 0.001, 1);
    sim.reset(Vec2(0.3, 0.8), Vec2::Zero());
    for (auto _ : state) {
        benchmark::DoNotOptimize(sim.step(Vec2(15.0, 10.0)));
        if (sim.time() > 1.0) sim.reset(Vec2(0.3, 0.8), Vec2::Zero());
    }
}
BENCHMARK(BM_PlantStep);

}  // namespace
}  // namespace exo

BENCHMARK_MAIN();
