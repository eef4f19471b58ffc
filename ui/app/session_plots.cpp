#include "ui/app/session_plots.h"

#include <QCheckBox>
#include <QVBoxLayout>

#include "ui/app/units.h"
#include "ui/plot/plot_widget.h"

namespace exo::ui {

// Stable addresses: each canvas keeps pointers to these.
struct SessionPlots::Channels {
    std::array<SeriesData, kJoints> q, q_des, error, u, u_model, u_robust;
    SeriesData s_norm, w_norm;
    std::array<SeriesData, kMaxLoggedParameters> parameters;
};

namespace {
enum Canvas { kAngle0, kAngle1, kError, kTorque0, kTorque1, kSNorm, kWNorm, kTheta };
}

SessionPlots::SessionPlots(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("sessionPlots"));
    setAccessibleName(tr("Live plots"));
    whole_ = new QCheckBox(tr("Show the whole session (else the last 10 s)"), this);
    whole_->setObjectName(QStringLiteral("sessionWholeSessionCheck"));
    whole_->setAccessibleName(tr("Show the whole session"));
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->addWidget(whole_);
    connect(whole_, &QCheckBox::toggled, this, [this](bool on) {
        plot_->setWholeSession(on);
        plot_->update();
    });
    build();
}

SessionPlots::~SessionPlots() = default;

void SessionPlots::build() {
    // The canvases point into the channels: a new session gets both anew.
    auto* old = plot_;
    plot_ = new PlotWidget(this);
    plot_->setObjectName(QStringLiteral("sessionPlotWidget"));
    plot_->setAccessibleName(tr("Live plots of the session"));
    if (old != nullptr) {
        layout_->replaceWidget(old, plot_);
        delete old;
    } else {
        layout_->addWidget(plot_, 1);
    }
    ch_ = std::make_unique<Channels>();
    parameters_shown_ = 0;
    plot_->setGridColumns(2);
    const QString joint[kJoints] = {tr("shoulder"), tr("elbow")};
    for (int j = 0; j < kJoints; ++j) {
        PlotCanvas& c = plot_->addCanvas();
        c.setTitle(tr("Angle, %1: desired and measured").arg(joint[j]));
        c.setYAxis(tr("angle"), tr("°"), 0);
        c.setYRangeAuto(5.0);
        c.addSeries(tr("desired"), ch_->q_des[j], {.colorIndex = 0, .dashed = true});
        c.addSeries(tr("measured"), ch_->q[j], {.colorIndex = 1});
    }
    PlotCanvas& e = plot_->addCanvas();
    e.setTitle(tr("Tracking error"));
    e.setYAxis(tr("error"), tr("°"), 1);
    e.setYRangeAuto(0.5);
    for (int j = 0; j < kJoints; ++j) e.addSeries(joint[j], ch_->error[j]);
    for (int j = 0; j < kJoints; ++j) {
        PlotCanvas& c = plot_->addCanvas();
        c.setTitle(tr("Torques, %1").arg(joint[j]));
        c.setYAxis(tr("torque"), tr("N m"), 1);
        c.setYRangeAuto(1.0);
        c.addSeries(tr("u"), ch_->u[j]);
        c.addSeries(tr("u_NN"), ch_->u_model[j]);
        c.addSeries(tr("u_SM"), ch_->u_robust[j]);
    }
    PlotCanvas& s = plot_->addCanvas();
    s.setTitle(tr("||s|| against delta"));
    s.setYAxis(tr("||s||"), tr("rad/s"), 2);
    s.setYRangeAuto(0.1, true);
    s.addSeries(tr("||s||"), ch_->s_norm);
    s.addMarker(tr("delta"), delta_);
    PlotCanvas& w = plot_->addCanvas();
    w.setTitle(tr("||W_hat||"));
    w.setYAxis(tr("||W_hat||"), QString(), 2);
    w.setYRangeAuto(0.1, true);
    w.addSeries(tr("||W_hat||"), ch_->w_norm);
    PlotCanvas& p = plot_->addCanvas();
    const bool nn = controller_kind_ == QStringLiteral("nn-itsm");
    p.setTitle(nn ? tr("theta_hat") : tr("Parameter estimates"));
    p.setYAxis(nn ? tr("theta") : tr("estimate"), QString(), 2);
    p.setYRangeAuto(0.1);
    plot_->setWholeSession(whole_->isChecked());
}

void SessionPlots::begin(const QString& controller_kind, double delta) {
    controller_kind_ = controller_kind;
    delta_ = delta;
    build();
}

void SessionPlots::clear() {
    build();
    plot_->update();
}

bool SessionPlots::isEmpty() const {
    if (!ch_->s_norm.empty() || !ch_->w_norm.empty()) return false;
    for (int j = 0; j < kJoints; ++j) {
        const auto k = static_cast<std::size_t>(j);
        for (const SeriesData* d : {&ch_->q[k], &ch_->q_des[k], &ch_->error[k], &ch_->u[k],
                                    &ch_->u_model[k], &ch_->u_robust[k]}) {
            if (!d->empty()) return false;
        }
    }
    for (const SeriesData& p : ch_->parameters) {
        if (!p.empty()) return false;
    }
    return true;
}

void SessionPlots::addParameterSeries(int count) {
    PlotCanvas& p = plot_->canvas(kTheta);
    const bool nn = controller_kind_ == QStringLiteral("nn-itsm");
    for (int i = parameters_shown_; i < count; ++i) {
        p.addSeries(nn ? tr("theta%1").arg(i + 1) : tr("p%1").arg(i + 1),
                    ch_->parameters[static_cast<std::size_t>(i)]);
    }
    parameters_shown_ = count;
}

void SessionPlots::append(const TelemetrySample& x) {
    const double t = x.t;
    for (int j = 0; j < kJoints; ++j) {
        const auto k = static_cast<std::size_t>(j);
        ch_->q[k].append(t, toDegrees(x.q[j]));
        ch_->q_des[k].append(t, toDegrees(x.q_des[j]));
        ch_->error[k].append(t, toDegrees(x.q_des[j] - x.q[j]));
        ch_->u[k].append(t, x.u[j]);
        ch_->u_model[k].append(t, x.u_model[j]);
        ch_->u_robust[k].append(t, x.u_robust[j]);
    }
    ch_->s_norm.append(t, x.s_norm);
    ch_->w_norm.append(t, x.w_norm);
    const int n = std::min<int>(x.parameter_count, kMaxLoggedParameters);
    if (n > parameters_shown_) addParameterSeries(n);
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        ch_->parameters[k].append(t, x.parameters[k]);
    }
}

void SessionPlots::repaintPlots() { plot_->update(); }

}  // namespace exo::ui
