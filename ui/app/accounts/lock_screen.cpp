#include "ui/app/accounts/lock_screen.h"

#include <QEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/app/accounts/login_form.h"
#include "ui/app/session/estop_button.h"

namespace exo::ui {
namespace {

QLabel* bigLabel(const QString& name, double scale, QWidget* parent) {
    auto* l = new QLabel(parent);
    l->setObjectName(name);
    l->setTextFormat(Qt::PlainText);
    l->setWordWrap(true);
    l->setAlignment(Qt::AlignCenter);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * scale);
    f.setBold(scale > 1.0);
    l->setFont(f);
    return l;
}

}  // namespace

LockScreen::LockScreen(QWidget* area) : QWidget(area) {
    setObjectName(QStringLiteral("lockScreen"));
    setAccessibleName(tr("Locked screen"));
    setAutoFillBackground(true);
    QPalette p = palette();
    p.setColor(QPalette::Window, QColor(0xe9, 0xee, 0xf3));
    setPalette(p);

    title_ = bigLabel(QStringLiteral("lockTitle"), 2.0, this);
    title_->setText(tr("ExoRehab is locked"));
    who_ = bigLabel(QStringLiteral("lockWho"), 1.15, this);
    session_ = bigLabel(QStringLiteral("lockSessionLine"), 1.5, this);
    session_->setAccessibleName(tr("Session state"));
    estop_ = makeEmergencyStopButton(QStringLiteral("lockEmergencyStopButton"), this);
    estop_->setMinimumWidth(380);
    connect(estop_, &QPushButton::clicked, this, &LockScreen::emergencyStopRequested);
    form_ = new LoginForm(QStringLiteral("lock"), tr("Unlock"), this);
    form_->setMaximumWidth(420);

    auto* column = new QVBoxLayout(this);
    column->addStretch(1);
    column->addWidget(title_);
    column->addWidget(who_);
    column->addSpacing(16);
    column->addWidget(session_);
    column->addWidget(estop_, 0, Qt::AlignHCenter);
    column->addSpacing(24);
    column->addWidget(form_, 0, Qt::AlignHCenter);
    column->addStretch(2);
    setSessionLine(QString(), QString());
    area->installEventFilter(this);
    setGeometry(area->rect());
    hide();
}

void LockScreen::lock(const QString& why, const QString& user_name) {
    who_->setText(why);
    // Nobody to unlock for after a log-out: the button says what it does then.
    form_->button()->setText(user_name.isEmpty() ? tr("Log in") : tr("Unlock"));
    form_->setUserName(user_name);
    form_->clearPassword();
    form_->setMessage(QString());
    form_->setBusy(false);
    setGeometry(parentWidget()->rect());
    show();
    raise();
    form_->focusFirstEmpty();
}

void LockScreen::unlock() {
    form_->clearPassword();
    hide();
}

void LockScreen::setSessionLine(const QString& state, const QString& times) {
    const bool running = !state.isEmpty();
    session_->setText(running ? tr("Session: %1   %2").arg(state, times)
                              : tr("No session is running."));
}

QString LockScreen::sessionLine() const { return session_->text(); }

bool LockScreen::eventFilter(QObject* watched, QEvent* event) {
    if (watched == parentWidget() && event->type() == QEvent::Resize)
        setGeometry(parentWidget()->rect());
    return QWidget::eventFilter(watched, event);
}

bool LockScreen::focusNextPrevChild(bool next) {
    const QList<QWidget*> chain{form_->userEdit(), form_->passwordEdit(), form_->button(), estop_};
    int i = static_cast<int>(chain.indexOf(focusWidget()));
    const int n = static_cast<int>(chain.size());
    i = i < 0 ? 0 : (i + (next ? 1 : n - 1)) % n;
    chain[i]->setFocus(next ? Qt::TabFocusReason : Qt::BacktabFocusReason);
    return true;
}

}  // namespace exo::ui
