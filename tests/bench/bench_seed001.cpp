// Speed of the seed-001 controllers' steps (Berghuis adaptive and known-parameter,
// Slotine-Li, PD + gravity) on both plants' models, and the payload-arm study run.
// Linked into exorehab_bench (bench_control.cpp holds BENCHMARK_MAIN).
#include <memory>

#include <benchmark/benchmark.h>

#include "core/control/berghuis_controller.h"
#include "core/control/pd_gravity_controller.h"
#include "core/control/slotine_li_controller.h"
#include "core/exercise/line_trajectory.h"
#include "core/model/plant_choice.h"

namespace exo {
namespace {

PlantChoice plantOf(int kind) {
    PlantChoice plant;
    plant.kind = kind == 0 ? PlantKind::Exo : PlantKind::PayloadArm;
    plant.subject = parseSubject("s2");
    return plant;
}

std::unique_ptr<Controller> make(const char* which, const PlantChoice& plant) {
    std::shared_ptr<const LinearModel> model = makeLinearModel(plant);
    const std::string w = which;
    if (w == "berghuis") {
        return std::make_unique<BerghuisController>(BerghuisParams{}, model,
                                                    deviceParameters(plant), true);
    }
    if (w == "berghuis-known") {
        return std::make_unique<BerghuisController>(BerghuisParams{}, model, trueParameters(plant),
                                                    false);
    }
    if (w == "slotine-li") {
        return std::make_unique<SlotineLiController>(SlotineLiParams{}, model,
                                                     deviceParameters(plant));
    }
    return std::make_unique<PdGravityController>(PdGravityParams{}, model, trueParameters(plant));
}

// state.range(0): 0 = the exoskeleton's 14-parameter model, 1 = the payload arm's one.
void stepBench(benchmark::State& state, const char* which) {
    auto controller = make(which, plantOf(static_cast<int>(state.range(0))));
    const Exercise exercise = paperProtocol();
    long k = 0;
    for (auto _ : state) {
        const double t = static_cast<double>(k++ % 1000) * 0.001;
        DesiredState d = desiredAt(exercise, t);
        const Vec2 q = d.q + Vec2(0.01, -0.02);
        const Vec2 dq = d.dq + Vec2(0.05 * std::sin(t), 0.03);
        benchmark::DoNotOptimize(controller->step({t, q, dq, d}));
        if (k % 1000 == 0) controller->clearLearnedState();  // keep the estimate bounded
    }
}

void BM_BerghuisStep(benchmark::State& s) { stepBench(s, "berghuis"); }
void BM_BerghuisKnownStep(benchmark::State& s) { stepBench(s, "berghuis-known"); }
void BM_SlotineLiStep(benchmark::State& s) { stepBench(s, "slotine-li"); }
void BM_PdGravityStep(benchmark::State& s) { stepBench(s, "pd"); }
BENCHMARK(BM_BerghuisStep)->Arg(0)->Arg(1);
BENCHMARK(BM_BerghuisKnownStep)->Arg(0)->Arg(1);
BENCHMARK(BM_SlotineLiStep)->Arg(0)->Arg(1);
BENCHMARK(BM_PdGravityStep)->Arg(0)->Arg(1);

}  // namespace
}  // namespace exo
