#include "ui/app/accounts/login_dialog.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/accounts/login_form.h"

namespace exo::ui {

LoginDialog::LoginDialog(AppContext& context, QWidget* parent)
    : QDialog(parent), context_(context) {
    setObjectName(QStringLiteral("loginDialog"));
    setWindowTitle(tr("ExoRehab: log in"));
    auto* title = new QLabel(tr("Log in to ExoRehab"), this);
    QFont f = title->font();
    f.setPointSizeF(f.pointSizeF() * 1.5);
    f.setBold(true);
    title->setFont(f);
    form_ = new LoginForm(QStringLiteral("login"), tr("Log in"), this);
    auto* quit = new QPushButton(tr("Quit"), this);
    quit->setObjectName(QStringLiteral("loginQuitButton"));
    quit->setAutoDefault(false);
    auto* column = new QVBoxLayout(this);
    column->addWidget(title);
    column->addWidget(form_);
    column->addWidget(quit, 0, Qt::AlignLeft);
    setMinimumWidth(420);
    connect(form_, &LoginForm::submitted, this, &LoginDialog::tryLogin);
    connect(quit, &QPushButton::clicked, this, &QDialog::reject);
}

void LoginDialog::tryLogin(const QString& user_name, const QString& password) {
    form_->setBusy(true);
    form_->setMessage(QString());
    requestLogin(context_, this, user_name, password, [this](DbResult<accounts::LoginResult> r) {
        form_->setBusy(false);
        form_->clearPassword();
        if (!r.ok()) {
            form_->setMessage(tr("The login could not be checked: %1").arg(r.error));
            return;
        }
        if (!r.value->ok()) {
            form_->setMessage(AccountText::login(*r.value));
            form_->focusFirstEmpty();
            return;
        }
        context_.user.signIn(*r.value->actor);
        accept();
    });
}

}  // namespace exo::ui
