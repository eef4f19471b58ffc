#include "ui/app/session/session_banner.h"

#include <algorithm>

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>

#include "ui/app/session/estop_button.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"

namespace exo::ui {

SessionBanner::SessionBanner(SessionPage& page, QTabWidget& pages, QLabel& header, QWidget* parent)
    : QWidget(parent), header_(header), page_(page), pages_(pages) {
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
    // As low as the header and tab rows it covers, its two lines still whole.
    estop_ = makeEmergencyStopButton(QStringLiteral("bannerEmergencyStopButton"), this, 12);
    estop_->setMinimumHeight(52);
    estop_->setMinimumWidth(200);
    show_->setMinimumHeight(44);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 2, 2, 2);
    layout->addWidget(line_, 1);
    layout->addWidget(show_);
    layout->addWidget(estop_);

    connect(show_, &QPushButton::clicked, this, [this] { pages_.setCurrentWidget(&page_); });
    connect(estop_, &QPushButton::clicked, &page_, &SessionPage::emergencyStop);
    connect(&pages_, &QTabWidget::currentChanged, this, &SessionBanner::follow);
    parent->installEventFilter(this);  // placed again when the window is resized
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
        const QString text = tr("Session: %1 · %2").arg(page_.stateBar()->stateText(), times);
        line_->setToolTip(text);
        line_->setText(text);
        place();
        raise();
    }
    setVisible(shown);
}

bool SessionBanner::eventFilter(QObject* watched, QEvent* event) {
    if (watched == parentWidget() && event->type() == QEvent::Resize) place();
    return QWidget::eventFilter(watched, event);
}

void SessionBanner::place() {
    QWidget* parent = parentWidget();
    const QTabBar* tabs = pages_.tabBar();
    // From right of the last tab and of the header's words to the window's edge, from the top
    // to the tab row's bottom.
    const QRect last = tabs->tabRect(tabs->count() - 1);
    const int words = header_.mapTo(parent, QPoint(0, 0)).x() + header_.contentsMargins().left() +
                      header_.fontMetrics().horizontalAdvance(header_.text());
    const int left = std::max(tabs->mapTo(parent, last.topRight()).x(), words) + 12;
    const int bottom = tabs->mapTo(parent, QPoint(0, tabs->height())).y();
    const int width = std::max(parent->width() - left - 4, 0);
    setGeometry(left, header_.mapTo(parent, QPoint(0, 0)).y(), width,
                std::max(bottom - header_.mapTo(parent, QPoint(0, 0)).y(), 0));
    line_->setMaximumWidth(
        std::max(width - show_->sizeHint().width() - estop_->minimumWidth() - 24, 120));
}

}  // namespace exo::ui
