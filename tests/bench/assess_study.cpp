// The assessment's accuracy over seeds (issue 21): per seed the estimate against the simulated
// truth; over the seeds each figure's largest error, how often its 95 % interval covers the
// truth, and the minimal detectable change MDC95 = 1.96 sqrt(2) SEM with the SEM the standard
// deviation of the repeated assessments (one subject, seeds standing for the repeats).
//   exorehab_assess_study --seeds 20 [--subject issue|s1|s2|MASS:HEIGHT|FILE.yaml]
//                         [--backend sim|can-emulated] [--velocity-noise 0.01] [--repeats 3]
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/config/subject_file.h"
#include "core/runtime/log_setup.h"
#include "services/impedance/not_fitted_text.h"
#include "tests/services/assessment_test_support.h"

namespace exo {
namespace {

struct Figure {
    const char* name;
    services::EstimateFigure services::JointImpedance::*member;
    double JointImpedanceTruth::*truth;
};

const Figure kFigures[] = {
    {"stiffness", &services::JointImpedance::stiffness, &JointImpedanceTruth::stiffness},
    {"damping", &services::JointImpedance::damping, &JointImpedanceTruth::damping},
    {"rest_angle", &services::JointImpedance::rest_angle, &JointImpedanceTruth::rest_angle},
    {"reflex_gain", &services::JointImpedance::reflex_gain, &JointImpedanceTruth::reflex_gain},
    {"reflex_threshold", &services::JointImpedance::reflex_threshold,
     &JointImpedanceTruth::reflex_threshold},
};

int run(int argc, char** argv) {
    CLI::App app{"the assessment's accuracy, interval coverage and MDC over seeds"};
    std::string subject = "issue", backend = "sim";
    int seeds = 20, first = 1;
    double noise = 0.01;
    AssessmentOptions protocol;
    services::EstimateOptions fit;
    app.add_option("--subject", subject,
                   "issue (the issue's example), s1, s2, MASS:HEIGHT, FILE.yaml");
    app.add_option("--seeds", seeds, "how many seeds");
    app.add_option("--first-seed", first, "the first seed");
    app.add_option("--backend", backend, "sim or can-emulated");
    app.add_option("--velocity-noise", noise, "rad/s");
    app.add_option("--repeats", protocol.repeats, "of the protocol's stretches");
    app.add_option("--filter-half-window", fit.filter_half_window,
                   "the estimate's filter, samples");
    app.add_option("--decimation", fit.decimation, "the estimate's decimation");
    app.add_option("--block", fit.block_s, "s, the intervals' blocks");
    CLI11_PARSE(app, argc, argv);
    setUpLogging(false);
    const SubjectSpec spec =
        subject == "issue" ? test::issueSubject() : parseSubjectOrFile(subject);

    std::vector<test::AssessmentRun> runs;
    for (int s = 0; s < seeds; ++s) {
        test::AssessmentRun a = test::runAssessment(spec, static_cast<std::uint64_t>(first + s),
                                                    noise, backend, protocol);
        services::EstimateOptions o = fit;
        const services::EstimateOptions as_run =
            services::estimateOptionsFor(a.run, a.report.segments);
        o.segments = as_run.segments;
        o.end_feel = as_run.end_feel;
        a.estimate = services::estimateImpedance(
            a.log, ArmDynamics::exoAlone(a.run.plant.params, a.run.plant.subject), o);
        a.log = {};  // the figures are all that is kept
        a.samples = {};
        fmt::print("seed {:3}:", first + s);
        for (int j = 0; j < kJoints; ++j) {
            const auto& f = a.estimate.joints[j];
            if (!f.fitted) {
                fmt::print("  {} not fitted ({})", kJointNames[j],
                           services::notFittedText(f.why_not));
                continue;
            }
            fmt::print("  {} K {:.3f} B {:.3f} q0 {:.3f} R {:.3f} vth {:.3f} R2 {:.4f}",
                       kJointNames[j], f.stiffness.value, f.damping.value, f.rest_angle.value,
                       f.reflex_gain.value, f.reflex_threshold.value, f.r2);
        }
        fmt::print("\n");
        std::fflush(stdout);
        runs.push_back(std::move(a));
    }
    fmt::print("\nsubject {}, backend {}, velocity noise {} rad/s, {} seeds, {} repeats\n",
               spec.label, backend, noise, seeds, protocol.repeats);
    // covered: over the seeds whose figure is identified (a threshold without a reflex is not:
    // its interval is then the range searched); width: the intervals' mean width.
    fmt::print("{:<9} {:<17} {:>9} {:>9} {:>9} {:>10} {:>9} {:>9} {:>9}\n", "joint", "figure",
               "truth", "mean", "sd", "max err %", "covered", "MDC95", "width");
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedanceTruth truth = runs.front().truth(j);
        for (const Figure& fig : kFigures) {
            const double t = truth.*fig.truth;
            double sum = 0.0, sum2 = 0.0, worst = 0.0, width = 0.0;
            int covered = 0, n = 0, identified = 0;
            for (const auto& a : runs) {
                const auto& ji = a.estimate.joints[j];
                if (!ji.fitted) continue;
                const services::EstimateFigure& e = ji.*fig.member;
                ++n;
                sum += e.value;
                sum2 += e.value * e.value;
                worst = std::max(worst, std::fabs(e.value - t));
                width += e.ci_high - e.ci_low;
                if (fig.member == &services::JointImpedance::reflex_threshold &&
                    !ji.threshold_identified) {
                    continue;
                }
                ++identified;
                covered += e.ci_low <= t && t <= e.ci_high;
            }
            if (n == 0) continue;
            const double mean = sum / n;
            const double sd =
                n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : 0.0;
            const std::string err = t != 0.0 ? fmt::format("{:.1f}", 100.0 * worst / std::fabs(t))
                                             : fmt::format("abs {:.3f}", worst);
            const std::string cover = identified > 0
                                          ? fmt::format("{:>5}/{:<3}", covered, identified)
                                          : std::string("  not id.");
            fmt::print("{:<9} {:<17} {:9.4f} {:9.4f} {:9.4f} {:>10} {:>9} {:9.4f} {:9.4f}\n",
                       kJointNames[j], fig.name, t, mean, sd, err, cover,
                       1.96 * std::sqrt(2.0) * sd, width / n);
        }
    }
    return 0;
}

}  // namespace
}  // namespace exo

int main(int argc, char** argv) {
    try {
        return exo::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "exorehab_assess_study: %s\n", e.what());
        return 1;
    }
}
