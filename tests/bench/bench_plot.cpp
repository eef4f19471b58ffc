// The GUI thread's plot work per frame on the session page.
// BM_SessionPage8Frame: the Session page's own live plots (ui::SessionPlots: the paper's 8
// plots, 14 series) at 1600x1000, fed 33 samples a frame (1 kHz at 30 Hz), a 10 s window,
// painted through the PlotWidget (the paintEvent the screen runs). Each iteration paints one
// frame with the static layers cached (today's path) and one without (the path before),
// alternating, each on its own widget fed the same samples; the counters are each side's
// median frame and their ratio.
// BM_SessionPageFrame*: the older synthetic page (6 plots, 24 series, 1600x900).
// `--preview=FILE.png` / `--preview-pdf=FILE.pdf` write the plots to look at.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include <QApplication>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tests/bench/synthetic_telemetry.h"
#include "ui/app/session/session_plots.h"
#include "ui/plot/plot_widget.h"

namespace {

using namespace exo::ui;

constexpr double kDt = 0.001;
constexpr int kSamplesPerFrame = 33;
constexpr double kPi = 3.14159265358979323846;

// A session page's plots with signals shaped like a tracking session's.
class SessionPlots {
  public:
    SessionPlots() {
        series_.reserve(24);
        widget_.setGridColumns(2);
        widget_.resize(1600, 900);
        addAngle(QStringLiteral("Shoulder angle"), 40.0, 0.0);
        addAngle(QStringLiteral("Elbow angle"), 30.0, 0.7);
        PlotCanvas& error = widget_.addCanvas();
        error.setTitle(QStringLiteral("Tracking error"));
        error.setYAxis(QStringLiteral("error"), QStringLiteral("°"), 1);
        error.setYRangeAuto(0.5);
        add(error, QStringLiteral("shoulder"), [](double t) {
            return 2.0 * std::exp(-t / 4) * std::sin(3 * t) + 0.1 * std::sin(40 * t);
        });
        add(error, QStringLiteral("elbow"), [](double t) {
            return -1.5 * std::exp(-t / 5) * std::cos(2.5 * t) + 0.08 * std::sin(55 * t);
        });
        PlotCanvas& torque = widget_.addCanvas();
        torque.setTitle(QStringLiteral("Torques"));
        torque.setYAxis(QStringLiteral("torque"), QStringLiteral("N m"), 1);
        const char* parts[] = {"u", "u_NN", "u_SM"};
        for (int joint = 0; joint < 2; ++joint) {
            for (int k = 0; k < 3; ++k) {
                const double gain = (joint == 0 ? 6.0 : 3.0) / (k + 1);
                add(torque, QString("%1 %2").arg(joint == 0 ? "sh." : "el.", parts[k]),
                    [=](double t) {
                        return gain * std::sin(1.2 * t + k + joint) + 0.3 * std::sin(70 * t + k);
                    },
                    {joint * 3 + k, joint == 1});
            }
        }
        PlotCanvas& s = widget_.addCanvas();
        s.setTitle(QStringLiteral("Sliding surface"));
        s.setYAxis(QStringLiteral("||s||"), QStringLiteral("rad/s"), 2);
        s.setYRangeAuto(0.1);
        add(s, QStringLiteral("||s||"),
            [](double t) { return 0.8 * std::exp(-t / 3) + 0.02 * (1 + std::sin(30 * t)); });
        s.addMarker(QStringLiteral("δ = 0.05 rad/s"), 0.05);
        PlotCanvas& w = widget_.addCanvas();
        w.setTitle(QStringLiteral("Weights and parameters"));
        w.setYAxis(QStringLiteral("value"), {}, 2);
        add(w, QStringLiteral("||W||"), [](double t) { return 1.5 * (1 - std::exp(-t / 6)); });
        for (int k = 0; k < 10; ++k) {
            add(w, QString("θ%1").arg(k + 1),
                [=](double t) { return (0.1 * (k + 1) - 0.5) * (1 - std::exp(-t / (2 + k))); });
        }
    }

    void feed(int frames) {
        for (int f = 0; f < frames; ++f) {
            for (int k = 0; k < kSamplesPerFrame; ++k) {
                const double t = static_cast<double>(cycle_++) * kDt;
                for (auto& s : series_) s->data.append(t, s->signal(t));
            }
        }
    }

    PlotWidget& widget() { return widget_; }

  private:
    struct Live {
        std::function<double(double)> signal;
        SeriesData data;
    };

    template <typename F>
    void add(PlotCanvas& canvas, const QString& name, F f, SeriesStyle style = {}) {
        series_.push_back(std::make_unique<Live>(Live{f, SeriesData{}}));
        canvas.addSeries(name, series_.back()->data, style);
    }

    void addAngle(const QString& title, double amplitude, double phase) {
        PlotCanvas& c = widget_.addCanvas();
        c.setTitle(title);
        c.setYAxis(QStringLiteral("angle"), QStringLiteral("°"), 0);
        c.setYRangeAuto(5.0);
        const double w = 2 * kPi / 8.0;
        add(c, QStringLiteral("desired"),
            [=](double t) { return amplitude * std::sin(w * t + phase); }, {0, true});
        add(c, QStringLiteral("measured"),
            [=](double t) {
                return amplitude * std::sin(w * (t - 0.08) + phase) + 0.2 * std::sin(45 * t);
            },
            {1, false});
    }

    PlotWidget widget_;
    std::vector<std::unique_ptr<Live>> series_;
    long cycle_ = 0;
};

void BM_SessionPageFrame(benchmark::State& state) {
    SessionPlots plots;
    plots.feed(300);  // 10 s of data: the window is full
    QImage image(1600, 900, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        plots.feed(1);
        plots.widget().render(&image);
        benchmark::ClobberMemory();
    }
    state.counters["points_last_series"] = plots.widget().lastDrawnPointCount(0, 1);
}
BENCHMARK(BM_SessionPageFrame)->Unit(benchmark::kMillisecond);

void BM_SessionPageFrameAntialiased(benchmark::State& state) {
    SessionPlots plots;
    for (int i = 0; i < plots.widget().canvasCount(); ++i)
        plots.widget().canvas(i).setAntialiasing(true);
    plots.feed(300);
    QImage image(1600, 900, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        plots.feed(1);
        plots.widget().render(&image);
    }
}
BENCHMARK(BM_SessionPageFrameAntialiased)->Unit(benchmark::kMillisecond);

// The whole-session view after 20 min: drawn from the 100 ms history.
void BM_WholeSessionFrame(benchmark::State& state) {
    SessionPlots plots;
    plots.feed(30 * 60 * 20);
    plots.widget().setWholeSession(true);
    QImage image(1600, 900, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        plots.feed(1);
        plots.widget().render(&image);
    }
}
BENCHMARK(BM_WholeSessionFrame)->Unit(benchmark::kMillisecond);

double medianOf(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_SessionPage8Frame(benchmark::State& state) {
    exo::ui::SessionPlots cached;  // the Session page's widget
    exo::ui::SessionPlots uncached;
    exo::ui::SessionPlots* sides[2] = {&cached, &uncached};
    for (exo::ui::SessionPlots* p : sides) {
        p->resize(1600, 1000);
        p->begin(0.05);
        p->show();  // offscreen: lays the page's plots out at their size
    }
    uncached.plotWidget()->setLayerCache(false);  // after begin(): it builds the canvases
    QApplication::processEvents();
    long cycle = 0;
    const auto feed = [&](int samples) {
        for (int k = 0; k < samples; ++k, ++cycle) {
            const exo::TelemetrySample x = exo::bench::syntheticTelemetry(cycle);
            for (exo::ui::SessionPlots* p : sides) p->append(x);
        }
    };
    feed(300 * kSamplesPerFrame);  // 10 s of data: the window is full
    QImage image(cached.plotWidget()->size(), QImage::Format_ARGB32_Premultiplied);
    std::vector<double> ms[2];
    for (auto _ : state) {
        feed(kSamplesPerFrame);
        for (int side = 0; side < 2; ++side) {
            const auto start = std::chrono::steady_clock::now();
            sides[side]->plotWidget()->render(&image);
            ms[side].push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
        }
        benchmark::ClobberMemory();
    }
    const double with = medianOf(ms[0]);
    const double without = medianOf(ms[1]);
    state.counters["cached_median_ms"] = with;
    state.counters["uncached_median_ms"] = without;
    state.counters["uncached_over_cached"] = with > 0.0 ? without / with : 0.0;
    state.counters["plot_w"] = cached.plotWidget()->width();
    state.counters["plot_h"] = cached.plotWidget()->height();
    state.counters["points_angle_measured"] = cached.plotWidget()->lastDrawnPointCount(0, 1);
}
BENCHMARK(BM_SessionPage8Frame)->Unit(benchmark::kMillisecond);

void writePreview(const char* path) {
    SessionPlots plots;
    plots.feed(30 * 25);  // 25 s into the session
    QImage image(1600, 900, QImage::Format_ARGB32_Premultiplied);
    plots.widget().render(&image);
    image.save(QString::fromLocal8Bit(path));
}

void writePdfPreview(const char* path) {
    SessionPlots plots;
    plots.feed(30 * 25);
    QPdfWriter writer(QString::fromLocal8Bit(path));
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageOrientation(QPageLayout::Landscape);
    writer.setResolution(600);
    for (int i = 0; i < plots.widget().canvasCount(); ++i)
        plots.widget().canvas(i).setAntialiasing(true);
    QPainter p(&writer);
    plots.widget().renderTo(p, QRectF(0, 0, writer.width(), writer.height()));
}

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--preview=", 10) == 0) {
            writePreview(argv[i] + 10);
            return 0;
        }
        if (std::strncmp(argv[i], "--preview-pdf=", 14) == 0) {
            writePdfPreview(argv[i] + 14);
            return 0;
        }
        args.push_back(argv[i]);
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
