#include "ui/app/accounts/first_admin_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "services/accounts/password_policy.h"
#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/form_widgets.h"

namespace exo::ui {

FirstAdminDialog::FirstAdminDialog(AppContext& context, QWidget* parent)
    : QDialog(parent), context_(context) {
    setObjectName(QStringLiteral("firstAdminDialog"));
    setWindowTitle(tr("ExoRehab: first administrator"));
    auto* intro = new QLabel(
        tr("This station has no account yet. Create the first administrator: they can then "
           "add the therapists' accounts. Keep the password safe: nobody can read it back."),
        this);
    intro->setWordWrap(true);
    user_ = makeLineEdit(QStringLiteral("firstAdminUserEdit"), tr("User name"), tr("e.g. amartin"),
                         this);
    display_ = makeLineEdit(QStringLiteral("firstAdminDisplayEdit"), tr("Display name"),
                            tr("e.g. Anna Martin"), this);
    password_ = makeLineEdit(QStringLiteral("firstAdminPasswordEdit"), tr("Password"),
                             tr("at least %1 characters").arg(accounts::kMinPasswordLength), this);
    repeat_ =
        makeLineEdit(QStringLiteral("firstAdminRepeatEdit"), tr("Password again"), QString(), this);
    password_->setEchoMode(QLineEdit::Password);
    repeat_->setEchoMode(QLineEdit::Password);
    user_error_ = makeErrorLabel(QStringLiteral("firstAdminUserError"), this);
    display_error_ = makeErrorLabel(QStringLiteral("firstAdminDisplayError"), this);
    password_error_ = makeErrorLabel(QStringLiteral("firstAdminPasswordError"), this);
    repeat_error_ = makeErrorLabel(QStringLiteral("firstAdminRepeatError"), this);
    result_ = makeErrorLabel(QStringLiteral("firstAdminResult"), this);

    auto* form = new QFormLayout;
    form->addRow(tr("User name"), fieldWithUnit(user_, QString(), user_error_, this));
    form->addRow(tr("Display name"), fieldWithUnit(display_, QString(), display_error_, this));
    form->addRow(tr("Password"), fieldWithUnit(password_, QString(), password_error_, this));
    form->addRow(tr("Password again"), fieldWithUnit(repeat_, QString(), repeat_error_, this));
    auto* buttons = new QDialogButtonBox(this);
    create_ =
        makeButton(QStringLiteral("firstAdminCreateButton"), tr("Create the administrator"), this);
    create_->setDefault(true);
    buttons->addButton(create_, QDialogButtonBox::AcceptRole);
    QPushButton* quit = buttons->addButton(tr("Quit"), QDialogButtonBox::RejectRole);
    quit->setObjectName(QStringLiteral("firstAdminQuitButton"));
    auto* column = new QVBoxLayout(this);
    column->addWidget(intro);
    column->addLayout(form);
    column->addWidget(result_);
    column->addWidget(buttons);
    setMinimumWidth(640);

    connect(password_, &QLineEdit::textChanged, this, &FirstAdminDialog::showPasswordProblems);
    connect(user_, &QLineEdit::textChanged, this, &FirstAdminDialog::showPasswordProblems);
    // Not QDialogButtonBox::accepted: the dialog closes only once the account is stored.
    connect(create_, &QPushButton::clicked, this, &FirstAdminDialog::create);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString FirstAdminDialog::userName() const { return user_->text().trimmed(); }

void FirstAdminDialog::showPasswordProblems() {
    // Only once something is typed: an empty field is said on Create.
    if (password_->text().isEmpty()) {
        setFieldError(password_error_, QString());
        return;
    }
    setFieldError(password_error_,
                  AccountText::passwordProblems(userName(), password_->text()).join('\n'));
    adjustSize();  // the message appears as it is typed: the dialog grows with it
}

bool FirstAdminDialog::check() {
    setFieldError(user_error_, userName().isEmpty() ? tr("Type a user name.") : QString());
    setFieldError(display_error_, display_->text().trimmed().isEmpty()
                                      ? tr("Type the name to show, e.g. Anna Martin.")
                                      : QString());
    const QStringList problems = AccountText::passwordProblems(userName(), password_->text());
    setFieldError(password_error_,
                  password_->text().isEmpty() ? tr("Type a password.") : problems.join('\n'));
    setFieldError(repeat_error_, repeat_->text() != password_->text()
                                     ? tr("The two passwords are not the same.")
                                     : QString());
    adjustSize();
    return !userName().isEmpty() && !display_->text().trimmed().isEmpty() &&
           !password_->text().isEmpty() && problems.isEmpty() &&
           repeat_->text() == password_->text();
}

void FirstAdminDialog::create() {
    setFieldError(result_, QString());
    if (!check()) return;
    create_->setEnabled(false);
    setFieldError(result_, QString());
    const accounts::PasswordCost cost = context_.password_cost;
    context_.worker.request<accounts::Actor>(
        this,
        [name = userName().toStdString(), display = display_->text().trimmed().toStdString(),
         password = password_->text().toStdString(), cost](db::Connection& c) {
            return accountService(c, cost).createFirstAdmin(name, display, password);
        },
        [this](DbResult<accounts::Actor> r) {
            create_->setEnabled(true);
            if (!r.ok()) {
                // A name the service refuses (characters, length): worded from its code.
                setFieldError(result_, tr("The account was not created: %1").arg(r.error));
                return;
            }
            context_.worker.announce(DatabaseWorker::Change::Audit, 0);
            accept();
        });
}

}  // namespace exo::ui
