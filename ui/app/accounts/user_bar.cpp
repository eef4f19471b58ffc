#include "ui/app/accounts/user_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "ui/app/common/form_widgets.h"

namespace exo::ui {

UserBar::UserBar(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("userBar"));
    who_ = new QLabel(this);
    who_->setObjectName(QStringLiteral("userLabel"));
    who_->setTextFormat(Qt::PlainText);
    QFont f = who_->font();
    f.setBold(true);
    who_->setFont(f);
    lock_ = makeButton(QStringLiteral("userLockButton"), tr("Lock"), this);
    lock_->setToolTip(
        tr("Cover the window until you type your password again. A running "
           "session goes on."));
    logout_ = makeButton(QStringLiteral("userLogoutButton"), tr("Log out"), this);
    accounts_ = makeButton(QStringLiteral("userAccountsButton"), tr("Accounts…"), this);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(accounts_);
    row->addWidget(who_);
    row->addWidget(lock_);
    row->addWidget(logout_);
    connect(lock_, &QPushButton::clicked, this, &UserBar::lockRequested);
    connect(logout_, &QPushButton::clicked, this, &UserBar::logoutRequested);
    connect(accounts_, &QPushButton::clicked, this, &UserBar::accountsRequested);
    setWho(QString());
}

void UserBar::setWho(const QString& who) {
    who_->setText(who.isEmpty() ? tr("Nobody is logged in") : tr("Logged in: %1").arg(who));
    who_->setAccessibleName(who_->text());
    lock_->setEnabled(!who.isEmpty());
    logout_->setEnabled(!who.isEmpty());
}

QString UserBar::text() const { return who_->text(); }

}  // namespace exo::ui
