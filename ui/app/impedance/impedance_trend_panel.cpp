#include "ui/app/impedance/impedance_trend_panel.h"

#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

#include "db/impedance_repository.h"
#include "ui/app/common/database_worker.h"
#include "ui/plot/plot_style.h"

namespace exo::ui {

ImpedanceTrendView::ImpedanceTrendView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("impedanceTrendView"));
    setMinimumHeight(300);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImpedanceTrendView::setTrend(report::ImpedanceTrend trend) {
    trend_ = std::move(trend);
    setVisible(!trend_.empty());
    update();
}

void ImpedanceTrendView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), plot_style::background());
    geometry_ = paintImpedanceTrends(p, QRectF(rect()), trend_, ImpedanceTrendLayout::JointRows);
}

ImpedanceTrendPanel::ImpedanceTrendPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("impedanceTrendPanel"));
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("impedanceTrendSummary"));
    summary_->setWordWrap(true);
    view_ = new ImpedanceTrendView(this);
    view_->setAccessibleName(tr("Joint impedance over the sessions"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(view_, 1);
    connect(&context_.worker, &DatabaseWorker::sessionsChanged, this, [this](qint64 subject_id) {
        if (subject_ != 0 && (subject_id == 0 || subject_id == subject_)) reload();
    });
    showSubject(0);
}

void ImpedanceTrendPanel::showSubject(std::int64_t subject_id) {
    if (subject_id == subject_ && subject_id != 0) return reload();
    subject_ = subject_id;
    view_->setTrend({});  // the previous subject's points go at once
    if (subject_ == 0) {
        summary_->setText(tr("Select a subject to see their joint impedance."));
        return;
    }
    summary_->setText(tr("Reading the joint impedance…"));
    reload();
}

void ImpedanceTrendPanel::reload() {
    const std::int64_t id = subject_;
    if (id == 0) return;
    context_.worker.request<report::ImpedanceTrend>(
        this,
        [id](db::Connection& c) {
            return report::impedanceTrend(db::ImpedanceRepository(c).listForSubject(id));
        },
        [this, id](DbResult<report::ImpedanceTrend> r) {
            if (id != subject_) return;  // another subject meanwhile
            if (!r.ok()) {
                summary_->setText(tr("Could not read the joint impedance: %1").arg(r.error));
                return;
            }
            summary_->setText(impedanceTrendSummary(*r.value));
            view_->setTrend(std::move(*r.value));
            emit trendShown(id);
        });
}

}  // namespace exo::ui
