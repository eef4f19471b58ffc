// `check-gains`: the gain conditions (4) and (7) of seed 001 for the Berghuis controller,
// with M_m, M_M and C_M over the box of the unknown parameters. Exits non-zero when (4)
// fails: the convergence proof does not cover those gains.
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "core/config/controller_factory.h"
#include "core/control/gain_conditions.h"
#include "core/model/plant_params.h"

namespace exo::cli {
namespace {

struct CheckGainsOptions {
    std::string plant = "payload-arm";
    std::string payload_range = "0:2";
    std::string subject = "s2";
    double uncertainty = 0.2;
    double lambda0 = 0.5;
    double kp = 75.0;
    double kd = 40.0;
};

std::pair<double, double> parseRange(const std::string& text) {
    const auto colon = text.find(':');
    if (colon != std::string::npos) {
        const auto lo = parseNumberText(text.substr(0, colon));
        const auto hi = parseNumberText(text.substr(colon + 1));
        if (lo && hi && *lo >= 0.0 && *lo <= *hi) return {*lo, *hi};
    }
    throw std::invalid_argument(fmt::format(
        "--payload-range '{}': expected MIN:MAX in kg with 0 <= MIN <= MAX, e.g. 0:2", text));
}

void runCheckGains(const CheckGainsOptions& o) {
    PlantChoice plant;
    plant.kind = parsePlantKind(o.plant);
    plant.subject = parseSubject(o.subject);
    ParamVector lo, hi;
    std::string box;
    if (plant.kind == PlantKind::PayloadArm) {
        const auto [min_kg, max_kg] = parseRange(o.payload_range);
        lo = ParamVector::Constant(1, min_kg);
        hi = ParamVector::Constant(1, max_kg);
        box = fmt::format("payload {} to {} kg", min_kg, max_kg);
    } else {
        if (!(o.uncertainty >= 0.0 && o.uncertainty < 1.0)) {
            throw std::invalid_argument("--uncertainty must be in [0, 1)");
        }
        const ParamVector theta = trueParameters(plant);
        lo = theta.cwiseMin(theta * (1.0 - o.uncertainty)).eval();
        hi = theta.cwiseMax(theta * (1.0 + o.uncertainty)).eval();
        box = fmt::format("subject {}, every parameter within +-{:.0f}%", plant.subject.label,
                          100.0 * o.uncertainty);
    }
    const auto model = makeLinearModel(plant);
    const ModelBounds b = modelBounds(*model, lo, hi);
    const GainVerdict v = checkGains(b, o.lambda0, Vec2::Constant(o.kp), Vec2::Constant(o.kd));
    fmt::print("plant {} ({})\n", plantKindName(plant.kind), box);
    fmt::print("bounds (6): M_m = {:.4f}, M_M = {:.4f}, C_M = {:.4f}\n", b.M_m, b.M_M, b.C_M);
    fmt::print("gains: lambda0 = {}, Kp = {} I, Kd = {} I\n", o.lambda0, o.kp, o.kd);
    fmt::print(
        "(4) lambda0 < min(Kd_m / (3 M_M + 2 C_M) = {:.4f}, 4 Kp_m / (Kd_M + Kd_m) = "
        "{:.4f}) = {:.4f}: {}\n",
        v.damping_bound, v.stiffness_bound, v.lambda0_max_4,
        v.holds_4 ? "holds (globally convergent)" : "FAILS");
    fmt::print("(7) lambda0 < sqrt(4 M_m Kp_m) / M_M = {:.4f}: {}\n", v.lambda0_max_7,
               v.holds_7 ? "holds (exponentially stable)" : "fails");
    if (!v.holds_4) {
        throw std::runtime_error(
            fmt::format("gain condition (4) fails: lambda0 = {} is not below {:.4f}", o.lambda0,
                        v.lambda0_max_4));
    }
}

}  // namespace

void addCheckGainsCommand(CLI::App& app) {
    auto o = std::make_shared<CheckGainsOptions>();
    CLI::App* cmd = app.add_subcommand(
        "check-gains", "the Berghuis gain conditions (4) and (7) of seed 001 over a parameter box");
    cmd->add_option("--plant", o->plant, "payload-arm or exo")->capture_default_str();
    cmd->add_option("--payload-range", o->payload_range, "MIN:MAX kg (payload-arm)")
        ->capture_default_str();
    cmd->add_option("--subject", o->subject, "exo, s1, s2 or MASS:HEIGHT (exo)")
        ->capture_default_str();
    cmd->add_option("--uncertainty", o->uncertainty,
                    "FRACTION: each exo parameter within +-FRACTION of the subject's")
        ->capture_default_str();
    cmd->add_option("--lambda0", o->lambda0, "L")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--kp", o->kp, "KP (Kp = KP I)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--kd", o->kd, "KD (Kd = KD I)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->callback([o] { runCheckGains(*o); });
}

}  // namespace exo::cli
