// exorehab_gui_impact [--seconds S] [--pairs N] [--spin-ms MS] [--uncached] [--config FILE.yaml]
// [--json F]:
// does the GUI disturb the real-time loop? The same paced session (NN-ITSM, subject s2, the
// paper's protocol, simulator) runs in pairs in one process: once headless, once with the
// Session page's live plots (SessionPlots, 1600x900, offscreen) fed from the LiveFeed and
// repainted every 33 ms on the GUI thread. The order alternates from pair to pair (H G, G H,
// ...) so that a drift in the machine's load does not favour one side. It prints each run's p99
// wake-up latency and overruns, the medians of each side and their ratios, and the GUI thread's
// work per frame (drain + repaint), median and p90. On a shared virtual machine one pair is
// noise (stalls of 10-30 ms come and go): take several. --spin-ms MS replaces the painting by
// a busy wait of MS per frame: a control for "any work on the other CPU".
// --uncached adds a third side to each round: the live plots without the cached static layers
// (the path before them), so that both paths' CPU is measured in one run. CPU: the process's
// (utime + stime from /proc/self/stat) and the GUI thread's (/proc/thread-self/stat), as a
// share of one core over the session's wall time.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <QApplication>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "core/config/controller_factory.h"
#include "core/runtime/realtime_setup.h"
#include "services/session/live_feed.h"
#include "services/session/session_service.h"
#include "ui/app/session/session_plots.h"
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

// CPU seconds (user + system) from a /proc/.../stat line: fields 14 and 15, after the
// command's closing parenthesis (the command itself may hold spaces).
double cpuSeconds(const char* stat_path) {
    std::ifstream in(stat_path);
    std::string line;
    std::getline(in, line);
    std::istringstream fields(line.substr(line.rfind(')') + 2));
    std::string field;
    double ticks = 0.0;
    for (int k = 3; k <= 15 && fields >> field; ++k) {
        if (k >= 14) ticks += std::stod(field);
    }
    return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// CPU use between construction and share(), as % of one core.
class CpuMeter {
  public:
    CpuMeter()
        : wall_(std::chrono::steady_clock::now()),
          process_(cpuSeconds("/proc/self/stat")),
          thread_(cpuSeconds("/proc/thread-self/stat")) {}
    // {process %, this thread %}; call it on the thread that built the meter.
    std::pair<double, double> share() const {
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
        return {100.0 * (cpuSeconds("/proc/self/stat") - process_) / wall,
                100.0 * (cpuSeconds("/proc/thread-self/stat") - thread_) / wall};
    }

  private:
    std::chrono::steady_clock::time_point wall_;
    double process_;
    double thread_;
};

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json figures(const services::SessionReport& r) {
    return {{"wakeup_latency_p99_us", r.loop.wakeup_latency_us.p99},
            {"wakeup_latency_max_us", r.loop.wakeup_latency_us.max},
            {"overruns", r.loop.overruns},
            {"cycles", r.loop.cycles},
            {"final_state", toString(r.loop.final_state)},
            {"realtime_setup", r.realtime_setup}};
}

struct GuiRun {
    services::SessionReport report;
    double process_cpu_percent = 0.0;
    double gui_thread_cpu_percent = 0.0;
    std::vector<double> frame_ms;
    std::uint64_t dropped = 0;
    long points_last_frame = 0;
};

// spin_ms > 0: a control experiment. The GUI thread drains the feed but, instead of painting,
// spins that long each frame: does any work on the other CPU cost the loop as much?
GuiRun runWithGui(QApplication& app, double seconds, const std::string& config, double spin_ms,
                  bool layer_cache) {
    ui::SessionPlots plots;
    plots.resize(1600, 900);
    plots.show();
    plots.begin(0.2);
    plots.plotWidget()->setLayerCache(layer_cache);
    const CpuMeter cpu;
    services::LiveFeed feed;
    std::atomic<bool> done{false};
    GuiRun run;
    std::thread worker([&] {
        run.report = pacedSession(seconds, config, &feed);
        done.store(true);
    });
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        const auto start = std::chrono::steady_clock::now();
        if (spin_ms > 0.0) {
            feed.drain([](const TimedEvent&) {}, [](const TelemetrySample&) {});
            while (
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count() < spin_ms) {
            }
        } else {
            feed.drain([](const TimedEvent&) {},
                       [&](const TelemetrySample& s) { plots.append(s); });
            plots.plotWidget()->repaint();  // synchronous: the frame's whole cost is measured
        }
        run.frame_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        if (done.load()) app.quit();
    });
    timer.start(33);
    app.exec();
    worker.join();
    std::tie(run.process_cpu_percent, run.gui_thread_cpu_percent) = cpu.share();
    run.dropped = feed.droppedSamples();
    run.points_last_frame = plots.plotWidget()->lastDrawnPointCount(0, 0);
    return run;
}

// With no overrun on the reference side, any overrun on the other is an unbounded ratio: null.
nlohmann::json overrunRatio(double with_gui, double headless) {
    if (headless > 0.0) return with_gui / headless;
    if (with_gui == 0.0) return 1.0;
    return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
    // As exorehab does: every thread but the session's stays off the session's CPU.
    const bool kept_off = std::getenv("EXOREHAB_SHARE_RT_CPU") == nullptr && keepOffLastCpu();
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    double seconds = 60.0;
    int pairs = 1;
    double spin_ms = 0.0;  // --spin-ms: the control experiment, see runWithGui
    std::string json_path;
    std::string config;  // e.g. a safety section that tolerates a loaded machine's stalls
    bool uncached = false;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--uncached") uncached = true;
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--uncached") {
            --i;  // a flag without a value
            continue;
        }
        if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
        if (flag == "--pairs") pairs = std::max(1, std::stoi(argv[i + 1]));
        if (flag == "--spin-ms") spin_ms = std::stod(argv[i + 1]);
        if (flag == "--json") json_path = argv[i + 1];
        if (flag == "--config") config = argv[i + 1];
    }

    // The sides of a round: headless, the live plots, and (--uncached) the live plots without
    // the cached layers; the order rotates from round to round (H G U, G U H, U H G, ...).
    enum Side { Headless, Gui, GuiUncached };
    const char* side_names[] = {"headless", "with_gui", "with_gui_uncached"};
    const int side_count = uncached ? 3 : 2;
    struct Figures {
        std::vector<double> latency, overruns, process_cpu, gui_thread_cpu, frame_ms;
    };
    Figures side_figures[3];
    nlohmann::json runs = nlohmann::json::array();
    std::uint64_t dropped = 0;
    long points_last_frame = 0;
    for (int pair = 0; pair < pairs; ++pair) {
        for (int k = 0; k < side_count; ++k) {
            const auto side = static_cast<Side>((k + pair) % side_count);
            std::fprintf(stderr, "round %d/%d: a %.0f s paced session, %s...\n", pair + 1, pairs,
                         seconds, side_names[side]);
            Figures& fig = side_figures[side];
            services::SessionReport report;
            if (side == Headless) {
                const CpuMeter cpu;
                report = pacedSession(seconds, config, nullptr);
                const auto [process, thread] = cpu.share();
                fig.process_cpu.push_back(process);
                fig.gui_thread_cpu.push_back(thread);  // this thread only supervises
            } else {
                GuiRun g = runWithGui(app, seconds, config, spin_ms, side == Gui);
                report = g.report;
                fig.frame_ms.insert(fig.frame_ms.end(), g.frame_ms.begin(), g.frame_ms.end());
                fig.process_cpu.push_back(g.process_cpu_percent);
                fig.gui_thread_cpu.push_back(g.gui_thread_cpu_percent);
                dropped += g.dropped;
                points_last_frame = g.points_last_frame;
            }
            fig.latency.push_back(report.loop.wakeup_latency_us.p99);
            fig.overruns.push_back(static_cast<double>(report.loop.overruns));
            nlohmann::json f = figures(report);
            f["pair"] = pair + 1;
            f["side"] = side_names[side];
            f["process_cpu_percent_of_a_core"] = fig.process_cpu.back();
            f["main_thread_cpu_percent_of_a_core"] = fig.gui_thread_cpu.back();
            runs.push_back(f);
        }
    }

    const auto medians = [&](Side side) {
        const Figures& f = side_figures[side];
        nlohmann::json m{{"wakeup_latency_p99_us", median(f.latency)},
                         {"overruns", median(f.overruns)},
                         {"process_cpu_percent_of_a_core", median(f.process_cpu)},
                         {"main_thread_cpu_percent_of_a_core", median(f.gui_thread_cpu)}};
        if (side != Headless) {
            m["gui_frames"] = f.frame_ms.size();
            m["gui_frame_ms_median"] = percentile(f.frame_ms, 0.5);
            m["gui_frame_ms_p90"] = percentile(f.frame_ms, 0.9);
        }
        return m;
    };
    const double lat_h = median(side_figures[Headless].latency);
    const double lat_g = median(side_figures[Gui].latency);
    const double over_h = median(side_figures[Headless].overruns);
    const double over_g = median(side_figures[Gui].overruns);
    const std::vector<double>& frame_ms = side_figures[Gui].frame_ms;
    nlohmann::json j{{"seconds", seconds},
                     {"pairs", pairs},
                     {"gui_side", spin_ms > 0.0 ? "spin " + std::to_string(spin_ms) + " ms a frame"
                                                : std::string("live plots")},
                     {"gui_threads_off_the_session_cpu", kept_off},
                     {"runs", runs},
                     {"headless_median", medians(Headless)},
                     {"with_gui_median", medians(Gui)},
                     {"p99_latency_ratio", lat_h > 0.0 ? lat_g / lat_h : 0.0},
                     {"overruns_ratio", overrunRatio(over_g, over_h)},
                     {"gui_frames", frame_ms.size()},
                     {"gui_frame_ms_median", percentile(frame_ms, 0.5)},
                     {"gui_frame_ms_p90", percentile(frame_ms, 0.9)},
                     {"feed_dropped_samples", dropped},
                     {"points_drawn_last_frame", points_last_frame}};
    if (uncached) j["with_gui_uncached_median"] = medians(GuiUncached);
    std::printf("%s\n", j.dump(2).c_str());
    if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << '\n';
    return 0;
}
