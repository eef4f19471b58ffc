#include "ui/app/session_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QTimer>

#include "ui/app/estop_button.h"
#include "ui/app/session_page.h"
#include "ui/app/session_state_bar.h"

namespace exo::ui {

SessionBanner::SessionBanner(SessionPage& page, QTabWidget& pages, QWidget* parent)
    : QWidget(parent), page_(page), pages_(pages) {
    setObjectName(QStringLiteral("sessionBanner"));
    setAccessibleName(tr("Running session"));
    setAttribute(Qt::WA_StyledBackground);  // the style sheet's background and border
    setStyleSheet(QStringLiteral(
        "#sessionBanner { background: #fff4ce; border: 2px solid #c8102e; border-radius: 6px; }"));
    line_ = new QLabel(this);
    line_->setObjectName(QStringLiteral("sessionBannerLine"));
    line_->setTextFormat(Qt::PlainText);
    QFont f = line_->font();
    f.setPointSizeF(f.pointSizeF() * 1.2);
    f.setBold(true);
    line_->setFont(f);
    show_ = new QPushButton(tr("Show the session"), this);
    show_->setObjectName(QStringLiteral("sessionBannerShowButton"));
    show_->setMinimumHeight(56);
    estop_ = makeEmergencyStopButton(QStringLiteral("bannerEmergencyStopButton"), this);
    // One row, as low as the button's two lines allow: the Session page already sets the
    // window's minimum height (every page counts), and the banner adds to it.
    estop_->setMinimumHeight(60);
    estop_->setMinimumWidth(260);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 2, 2, 2);
    layout->addWidget(line_, 1);
    layout->addWidget(show_);
    layout->addWidget(estop_);

    connect(show_, &QPushButton::clicked, this, [this] { pages_.setCurrentWidget(&page_); });
    connect(estop_, &QPushButton::clicked, &page_, &SessionPage::emergencyStop);
    connect(&pages_, &QTabWidget::currentChanged, this, &SessionBanner::follow);
    timer_ = new QTimer(this);
    timer_->setInterval(250);
    connect(timer_, &QTimer::timeout, this, &SessionBanner::follow);
    timer_->start();
    hide();
}

QString SessionBanner::line() const { return line_->text(); }

void SessionBanner::follow() {
    const bool shown = page_.sessionRunning() && pages_.currentWidget() != &page_;
    if (shown) {
        // The times in one line: the state bar breaks them over two.
        QString times = page_.stateBar()->timesShown();
        times.replace(QLatin1Char('\n'), QStringLiteral(" · "));
        line_->setText(tr("Session: %1 · %2").arg(page_.stateBar()->stateText(), times));
    }
    setVisible(shown);
}

}  // namespace exo::ui
