// exorehab_gui_impact [--seconds S] [--config FILE.yaml] [--json FILE]: does the GUI disturb the
// real-time loop? The same paced session (NN-ITSM, subject s2, the paper's protocol, simulator)
// runs twice in one process: once headless, once with the Session page's live plots (SessionPlots,
// 1600x900, offscreen) fed from the LiveFeed and repainted every 33 ms on the GUI thread.
// It prints each run's p99 wake-up latency and overruns, their ratios, and the GUI
// thread's work per frame (drain + repaint), median and p90.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <QApplication>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "app/services/live_feed.h"
#include "app/services/session_service.h"
#include "core/config/controller_factory.h"
#include "core/runtime/realtime_setup.h"
#include "ui/app/session_plots.h"
#include "ui/plot/plot_widget.h"

namespace {

using namespace exo;

services::SessionReport pacedSession(double seconds, const std::string& config,
                                     services::SessionListener* listener) {
    services::RunRequest request;
    request.config_path = config;
    request.subject = "s2";
    request.duration = seconds;
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "gui-impact";
    options.realtime = true;
    services::SessionControl control;
    return services::runSession(run, *controller, options, control, listener);
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

nlohmann::json figures(const services::SessionReport& r) {
    return {{"wakeup_latency_p99_us", r.loop.wakeup_latency_us.p99},
            {"wakeup_latency_max_us", r.loop.wakeup_latency_us.max},
            {"overruns", r.loop.overruns},
            {"cycles", r.loop.cycles},
            {"final_state", toString(r.loop.final_state)},
            {"realtime_setup", r.realtime_setup}};
}

}  // namespace

int main(int argc, char** argv) {
    // As exorehab does: every thread but the session's stays off the session's CPU.
    const bool kept_off = std::getenv("EXOREHAB_SHARE_RT_CPU") == nullptr && keepOffLastCpu();
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    double seconds = 60.0;
    std::string json_path;
    std::string config;  // e.g. a safety section that tolerates a loaded machine's stalls
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
        if (flag == "--json") json_path = argv[i + 1];
        if (flag == "--config") config = argv[i + 1];
    }

    std::fprintf(stderr, "headless: a %.0f s paced session...\n", seconds);
    const services::SessionReport headless = pacedSession(seconds, config, nullptr);

    std::fprintf(stderr, "with the GUI's live plots: the same session...\n");
    ui::SessionPlots plots;
    plots.resize(1600, 900);
    plots.show();
    plots.begin(QStringLiteral("nn-itsm"), 0.2);
    services::LiveFeed feed;
    std::atomic<bool> done{false};
    services::SessionReport with_gui;
    std::thread worker([&] {
        with_gui = pacedSession(seconds, config, &feed);
        done.store(true);
    });
    std::vector<double> frame_ms;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        const auto start = std::chrono::steady_clock::now();
        feed.drain([](const SessionEvent&) {}, [&](const TelemetrySample& s) { plots.append(s); });
        plots.plotWidget()->repaint();  // synchronous: the frame's whole cost is measured here
        frame_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        if (done.load()) app.quit();
    });
    timer.start(33);
    app.exec();
    worker.join();

    const double lat_ratio =
        headless.loop.wakeup_latency_us.p99 > 0.0
            ? with_gui.loop.wakeup_latency_us.p99 / headless.loop.wakeup_latency_us.p99
            : 0.0;
    // With no overrun headless, any overrun with the GUI is an unbounded ratio: null.
    nlohmann::json overrun_ratio = nullptr;
    if (headless.loop.overruns > 0) {
        overrun_ratio = static_cast<double>(with_gui.loop.overruns) /
                        static_cast<double>(headless.loop.overruns);
    } else if (with_gui.loop.overruns == 0) {
        overrun_ratio = 1.0;
    }
    nlohmann::json j{{"seconds", seconds},
                     {"gui_threads_off_the_session_cpu", kept_off},
                     {"headless", figures(headless)},
                     {"with_gui", figures(with_gui)},
                     {"p99_latency_ratio", lat_ratio},
                     {"overruns_ratio", overrun_ratio},
                     {"gui_frames", frame_ms.size()},
                     {"gui_frame_ms_median", percentile(frame_ms, 0.5)},
                     {"gui_frame_ms_p90", percentile(frame_ms, 0.9)},
                     {"feed_dropped_samples", feed.droppedSamples()},
                     {"points_drawn_last_frame", plots.plotWidget()->lastDrawnPointCount(0, 0)}};
    std::printf("%s\n", j.dump(2).c_str());
    if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << '\n';
    return 0;
}
