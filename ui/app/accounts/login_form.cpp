#include "ui/app/accounts/login_form.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/app/common/form_widgets.h"

namespace exo::ui {

LoginForm::LoginForm(const QString& prefix, const QString& button_text, QWidget* parent)
    : QWidget(parent) {
    setObjectName(prefix + QStringLiteral("Form"));
    user_ = makeLineEdit(prefix + QStringLiteral("UserEdit"), tr("User name"), QString(), this);
    password_ =
        makeLineEdit(prefix + QStringLiteral("PasswordEdit"), tr("Password"), QString(), this);
    password_->setEchoMode(QLineEdit::Password);
    button_ = makeButton(prefix + QStringLiteral("Button"), button_text, this);
    button_->setDefault(true);
    message_ = makeErrorLabel(prefix + QStringLiteral("Message"), this);
    auto* fields = new QFormLayout;
    fields->addRow(tr("User name"), user_);
    fields->addRow(tr("Password"), password_);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->addLayout(fields);
    column->addWidget(message_);
    column->addWidget(button_, 0, Qt::AlignRight);
    connect(button_, &QPushButton::clicked, this, &LoginForm::submit);
    connect(user_, &QLineEdit::returnPressed, this, &LoginForm::submit);
    connect(password_, &QLineEdit::returnPressed, this, &LoginForm::submit);
}

QString LoginForm::userName() const { return user_->text().trimmed(); }
void LoginForm::setUserName(const QString& name) { user_->setText(name); }
void LoginForm::setMessage(const QString& text) { setFieldError(message_, text); }
QString LoginForm::message() const {
    return message_->isVisibleTo(this) ? message_->text() : QString();
}
void LoginForm::clearPassword() { password_->clear(); }

void LoginForm::setBusy(bool busy) {
    user_->setEnabled(!busy);
    password_->setEnabled(!busy);
    button_->setEnabled(!busy);
}

void LoginForm::focusFirstEmpty() {
    (user_->text().isEmpty() ? user_ : password_)->setFocus(Qt::OtherFocusReason);
}

void LoginForm::submit() {
    if (!button_->isEnabled()) return;  // a check is under way
    if (userName().isEmpty()) {
        setMessage(tr("Type your user name."));
        user_->setFocus(Qt::OtherFocusReason);
        return;
    }
    if (password_->text().isEmpty()) {
        setMessage(tr("Type your password."));
        password_->setFocus(Qt::OtherFocusReason);
        return;
    }
    emit submitted(userName(), password_->text());
}

}  // namespace exo::ui
