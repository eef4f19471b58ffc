// The arm's hold, measured (issue 27): the peak |q_d - q| per joint from enable to the end of
// a session, cold and warm, for each controller and subject, with the hold and without it;
// and a simulated subject whose segments weigh 30 % more or less than the tables the hold
// believes. Prints a Markdown table; read by hand, never asserted.
//   build/tests/bench/exorehab_hold_figures [--duration 40] [--resources DIR]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/config/controller_factory.h"
#include "services/session/session_service.h"

namespace exo {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Peaks {
    Vec2 error = Vec2::Zero();
    double elbow_speed_on_approach = 0.0;
    std::string end;
};

class PeakListener final : public services::SessionListener {
  public:
    void onSample(const TelemetrySample& s) override {
        peaks.error = peaks.error.cwiseMax((s.q_des - s.q).cwiseAbs());
        if (s.state == SessionState::Preparing || s.state == SessionState::Approaching) {
            peaks.elbow_speed_on_approach =
                std::max(peaks.elbow_speed_on_approach, std::fabs(s.dq[1]));
        }
    }
    void onEvent(const SessionEvent&) override {}
    Peaks peaks;
};

struct Case {
    std::string controller;
    std::string subject;
};

std::string configFor(const std::string& controller, const std::string& resources) {
    if (controller == "nn-itsm") return "";
    return resources + "/config/" + controller + "-exo.yaml";
}

Peaks runOnce(const Case& c, const std::string& resources, double duration, bool hold,
              std::vector<std::uint8_t>& weights, bool warm) {
    services::RunRequest request;
    request.subject = c.subject;
    request.config_path = configFor(c.controller, resources);
    request.duration = duration;
    services::ResolvedRun run = services::resolveRun(request);
    run.config_file.session.hold.enabled = hold;
    auto controller = makeController(run.config, run.plant);
    if (warm && !weights.empty()) controller->loadLearnedState(weights);
    services::SessionOptions options;
    options.command = "hold-figures";
    services::SessionControl control;
    PeakListener listener;
    const services::SessionReport r =
        services::runSession(run, *controller, options, control, &listener);
    if (!warm) weights = controller->saveLearnedState();
    listener.peaks.end = toString(r.loop.final_state);
    return listener.peaks;
}

std::string writeSubjectFile(const std::string& dir, const std::string& mass_height, double scale) {
    const auto colon = mass_height.find(':');
    const std::string path =
        fmt::format("{}/subject-{}-{}.yaml", dir, mass_height.substr(0, colon), scale);
    std::ofstream(path) << fmt::format(
        "subject: {{mass: {}, height: {}, segment_mass_scale: {}}}\n", mass_height.substr(0, colon),
        mass_height.substr(colon + 1), scale);
    return path;
}

std::string cell(const Peaks& p) {
    return fmt::format("{:.2f} / {:.2f}{}", p.error[0] * kDeg, p.error[1] * kDeg,
                       p.end == "completed" ? "" : " (" + p.end + ")");
}

}  // namespace
}  // namespace exo

int main(int argc, char** argv) {
    using namespace exo;
    spdlog::set_level(spdlog::level::warn);
    double duration = 40.0;
    std::string resources = EXOREHAB_RESOURCE_DIR;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--duration") duration = std::stod(argv[i + 1]);
        if (flag == "--resources") resources = argv[i + 1];
    }
    const std::vector<std::string> controllers{"nn-itsm", "berghuis", "slotine-li", "pd"};
    const std::vector<std::string> subjects{"exo", "s1", "s2", "52:1.58", "120:1.96"};
    fmt::print(
        "Peak |q_d - q| from enable to the end, shoulder / elbow, degrees ({} s of the "
        "paper's exercise, simulator)\n\n",
        duration);
    fmt::print(
        "| controller | subject | cold, no hold | cold, hold | warm, no hold | warm, hold "
        "| elbow speed on the approach, cold hold (rad/s) |\n|---|---|---|---|---|---|---|\n");
    for (const auto& controller : controllers) {
        for (const auto& subject : subjects) {
            const Case c{controller, subject};
            std::vector<std::uint8_t> weights;
            const Peaks cold_off = runOnce(c, resources, duration, false, weights, false);
            const Peaks cold_on = runOnce(c, resources, duration, true, weights, false);
            const Peaks warm_off = runOnce(c, resources, duration, false, weights, true);
            const Peaks warm_on = runOnce(c, resources, duration, true, weights, true);
            fmt::print("| {} | {} | {} | {} | {} | {} | {:.3f} |\n", controller, subject,
                       cell(cold_off), cell(cold_on), cell(warm_off), cell(warm_on),
                       cold_on.elbow_speed_on_approach);
            std::fflush(stdout);
        }
    }
    const std::string dir = std::filesystem::temp_directory_path() / "exorehab-hold-figures";
    std::filesystem::create_directories(dir);
    fmt::print(
        "\nThe simulated subject's segments 30 % off the tables the hold believes (cold, "
        "hold on):\n\n| controller | subject | segments x0.7 | segments x1.3 |\n"
        "|---|---|---|---|\n");
    for (const auto& controller : controllers) {
        for (const std::string subject : {"72:1.69", "95:1.88", "52:1.58", "120:1.96"}) {
            std::vector<std::uint8_t> weights;
            const Peaks light = runOnce({controller, writeSubjectFile(dir, subject, 0.7)},
                                        resources, duration, true, weights, false);
            const Peaks heavy = runOnce({controller, writeSubjectFile(dir, subject, 1.3)},
                                        resources, duration, true, weights, false);
            fmt::print("| {} | {} | {} | {} |\n", controller, subject, cell(light), cell(heavy));
            std::fflush(stdout);
        }
    }
    return 0;
}
