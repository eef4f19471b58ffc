// The impedance fit (services/estimate, issue 21) of a 10-minute assessment's 1 kHz log: the
// target is under 1 s. The log is simulated once, before the timing.
#include <benchmark/benchmark.h>

#include "tests/services/assessment_test_support.h"

namespace exo {
namespace {

const test::AssessmentRun& tenMinuteAssessment() {
    static const test::AssessmentRun run = [] {
        AssessmentOptions o;
        o.repeats = 9;  // about 600 s of stretches and holds
        return test::runAssessment(test::issueSubject(), 1, 0.01, "sim", o);
    }();
    return run;
}

void BM_ImpedanceFit10min(benchmark::State& state) {
    const test::AssessmentRun& a = tenMinuteAssessment();
    const services::EstimateOptions options =
        services::estimateOptionsFor(a.run, a.report.segments);
    const ArmDynamics exo = ArmDynamics::exoAlone(a.run.plant.params, a.run.plant.subject);
    for (auto _ : state) {
        benchmark::DoNotOptimize(services::estimateImpedance(a.log, exo, options).joints[1].r2);
    }
    state.counters["log_s"] = static_cast<double>(a.log.size()) * a.run.config.period;
    state.counters["samples"] = static_cast<double>(a.log.size());
}
BENCHMARK(BM_ImpedanceFit10min)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace exo
BENCHMARK_MAIN();
