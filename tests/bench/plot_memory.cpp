// exorehab_plot_memory [--minutes M] [--json FILE]: the Session page's live plots' resident
// memory over a long session, and how long Start takes. The real widget (ui::SessionPlots,
// 1600x1000, offscreen) is built, started, fed M minutes (30 by default) of 1 kHz telemetry
// as fast as it goes (painted once per second of session), started again, and fed another
// 10 s. VmRSS (from /proc/self/status) is read at each step; the figures are the growth over
// idle (built, before the first Start), which the Session page may take at most 40 MB of
// during a 30-minute session, and the wall time of each Start (a freeze the user would see).
//   build/tests/bench/exorehab_plot_memory --minutes 30
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <QApplication>

#include <nlohmann/json.hpp>

#include "tests/bench/synthetic_telemetry.h"
#include "ui/app/session/session_plots.h"
#include "ui/plot/plot_widget.h"

namespace {

double residentMb() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
    }
    return -1.0;
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    double minutes = 30.0;
    std::string json_path;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--minutes") minutes = std::stod(argv[i + 1]);
        if (flag == "--json") json_path = argv[i + 1];
    }
    nlohmann::json j{{"minutes", minutes}, {"before_widget_mb", residentMb()}};
    exo::ui::SessionPlots plots;
    plots.resize(1600, 1000);
    plots.show();
    QApplication::processEvents();
    const double idle = residentMb();
    j["idle_mb"] = idle;

    long cycle = 0;
    const auto run = [&](double seconds) {
        const long end = cycle + static_cast<long>(seconds * 1000.0);
        for (; cycle < end; ++cycle) {
            plots.append(exo::bench::syntheticTelemetry(cycle));
            if (cycle % 1000 == 999) plots.plotWidget()->repaint();
        }
    };
    auto start = std::chrono::steady_clock::now();
    plots.begin(0.05);
    j["first_start_ms"] = msSince(start);
    j["after_first_start_mb"] = residentMb();
    run(10.0);
    j["after_10_s_mb"] = residentMb();
    run(minutes * 60.0 - 10.0);
    const double end_of_session = residentMb();
    j["end_of_session_mb"] = end_of_session;
    j["growth_over_idle_mb"] = end_of_session - idle;

    cycle = 0;  // a new session's clock starts again
    start = std::chrono::steady_clock::now();
    plots.begin(0.05);
    j["second_start_ms"] = msSince(start);
    j["after_second_start_mb"] = residentMb();
    run(10.0);
    j["second_session_10_s_mb"] = residentMb();
    std::printf("%s\n", j.dump(2).c_str());
    if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << '\n';
    return 0;
}
