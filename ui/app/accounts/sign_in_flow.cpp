#include "ui/app/accounts/sign_in_flow.h"

#include <QMessageBox>

#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/first_admin_dialog.h"
#include "ui/app/accounts/login_dialog.h"
#include "ui/app/accounts/login_form.h"

namespace exo::ui {

SignInFlow::SignInFlow(AppContext& context, QObject* parent) : QObject(parent), context_(context) {}

SignInFlow::~SignInFlow() {
    delete first_admin_;
    delete login_;
}

FirstAdminDialog* SignInFlow::firstAdminDialog() const { return first_admin_; }
LoginDialog* SignInFlow::loginDialog() const { return login_; }

void SignInFlow::start() {
    const accounts::PasswordCost cost = context_.password_cost;
    context_.worker.request<bool>(
        this, [cost](db::Connection& c) { return accountService(c, cost).hasAccounts(); },
        [this](DbResult<bool> r) {
            if (!r.ok()) {
                QMessageBox::critical(nullptr, tr("ExoRehab cannot read its accounts"),
                                      tr("The accounts cannot be read: %1").arg(r.error));
                emit cancelled();
                return;
            }
            if (*r.value)
                askLogin(QString());
            else
                askFirstAdmin();
        });
}

void SignInFlow::askFirstAdmin() {
    first_admin_ = new FirstAdminDialog(context_);
    first_admin_->setAttribute(Qt::WA_DeleteOnClose);
    connect(first_admin_, &QDialog::finished, this, [this](int result) {
        if (result != QDialog::Accepted) {
            emit cancelled();
            return;
        }
        askLogin(first_admin_->userName());
    });
    first_admin_->open();
}

void SignInFlow::askLogin(const QString& user_name) {
    login_ = new LoginDialog(context_);
    login_->setAttribute(Qt::WA_DeleteOnClose);
    login_->form()->setUserName(user_name);
    connect(login_, &QDialog::finished, this, [this](int result) {
        if (result == QDialog::Accepted)
            emit signedIn();
        else
            emit cancelled();
    });
    login_->open();
    login_->form()->focusFirstEmpty();
}

}  // namespace exo::ui
