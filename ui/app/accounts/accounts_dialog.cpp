#include "ui/app/accounts/accounts_dialog.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/form_widgets.h"

namespace exo::ui {
namespace {

enum Column { UserName, DisplayName, RoleColumn, State, ColumnCount };

QString stateText(const accounts::AccountInfo& a) {
    if (a.disabled) return AccountsDialog::tr("disabled");
    if (a.locked_until && *a.locked_until > std::chrono::system_clock::now())
        return AccountsDialog::tr("locked until %1").arg(AccountText::clockTime(*a.locked_until));
    return AccountsDialog::tr("active");
}

}  // namespace

AccountsDialog::AccountsDialog(AppContext& context, QWidget* parent)
    : QDialog(parent), context_(context) {
    setObjectName(QStringLiteral("accountsDialog"));
    setWindowTitle(tr("ExoRehab: accounts"));
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName(QStringLiteral("accountsTable"));
    table_->setHorizontalHeaderLabels({tr("User name"), tr("Name"), tr("Role"), tr("State")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);

    user_ =
        makeLineEdit(QStringLiteral("accountUserEdit"), tr("User name"), tr("e.g. bnoel"), this);
    display_ = makeLineEdit(QStringLiteral("accountDisplayEdit"), tr("Display name"),
                            tr("e.g. Bruno Noël"), this);
    role_ = new QComboBox(this);
    role_->setObjectName(QStringLiteral("accountRolePicker"));
    role_->addItem(AccountText::role(accounts::Role::Therapist),
                   static_cast<int>(accounts::Role::Therapist));
    role_->addItem(AccountText::role(accounts::Role::Admin),
                   static_cast<int>(accounts::Role::Admin));
    password_ = makeLineEdit(QStringLiteral("accountPasswordEdit"), tr("New password"), {}, this);
    repeat_ = makeLineEdit(QStringLiteral("accountRepeatEdit"), tr("Password again"), {}, this);
    password_->setEchoMode(QLineEdit::Password);
    repeat_->setEchoMode(QLineEdit::Password);
    password_error_ = makeErrorLabel(QStringLiteral("accountPasswordError"), this);
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("accountsMessage"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    add_ = makeButton(QStringLiteral("accountAddButton"), tr("Add the account"), this);
    set_password_ = makeButton(QStringLiteral("accountSetPasswordButton"),
                               tr("Set this password for the selected account"), this);
    disable_ = makeButton(QStringLiteral("accountDisableButton"),
                          tr("Disable the selected account"), this);
    disable_->setToolTip(tr("A disabled account cannot log in; the audit trail keeps its name."));

    auto* form = new QFormLayout;
    form->addRow(tr("User name"), user_);
    form->addRow(tr("Display name"), display_);
    form->addRow(tr("Role"), role_);
    form->addRow(tr("New password"), fieldWithUnit(password_, {}, password_error_, this));
    form->addRow(tr("Password again"), repeat_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add_);
    buttons->addWidget(set_password_);
    buttons->addWidget(disable_);
    auto* close = makeButton(QStringLiteral("accountsCloseButton"), tr("Close"), this);
    buttons->addStretch(1);
    buttons->addWidget(close);
    auto* column = new QVBoxLayout(this);
    column->addWidget(table_, 1);
    column->addLayout(form);
    column->addWidget(message_);
    column->addLayout(buttons);
    resize(760, 560);

    connect(add_, &QPushButton::clicked, this, &AccountsDialog::addAccount);
    connect(set_password_, &QPushButton::clicked, this, &AccountsDialog::setPassword);
    connect(disable_, &QPushButton::clicked, this, &AccountsDialog::disableSelected);
    connect(close, &QPushButton::clicked, this, &QDialog::accept);
    refresh();
}

QString AccountsDialog::selectedUser() const {
    const QList<QTableWidgetItem*> items = table_->selectedItems();
    return items.isEmpty() ? QString() : table_->item(items.first()->row(), UserName)->text();
}

void AccountsDialog::refresh() {
    const accounts::PasswordCost cost = context_.password_cost;
    context_.worker.request<std::vector<accounts::AccountInfo>>(
        this, [cost](db::Connection& c) { return accountService(c, cost).list(); },
        [this](DbResult<std::vector<accounts::AccountInfo>> r) {
            if (!r.ok()) {
                message_->setText(tr("The accounts cannot be read: %1").arg(r.error));
                return;
            }
            const QString keep = selectedUser();
            table_->setRowCount(static_cast<int>(r.value->size()));
            int row = 0;
            for (const accounts::AccountInfo& a : *r.value) {
                const QString cells[] = {QString::fromStdString(a.user_name),
                                         QString::fromStdString(a.display_name),
                                         AccountText::role(a.role), stateText(a)};
                for (int c = 0; c < ColumnCount; ++c)
                    table_->setItem(row, c, new QTableWidgetItem(cells[c]));
                if (cells[UserName] == keep) table_->selectRow(row);
                ++row;
            }
            table_->resizeColumnsToContents();
            emit refreshed();
        });
}

bool AccountsDialog::checkPassword(const QString& user_name) {
    QStringList problems = AccountText::passwordProblems(user_name, password_->text());
    if (password_->text().isEmpty()) problems = {tr("Type the new password.")};
    if (problems.isEmpty() && repeat_->text() != password_->text())
        problems << tr("The two passwords are not the same.");
    setFieldError(password_error_, problems.join('\n'));
    return problems.isEmpty();
}

void AccountsDialog::change(const QString& done_text, std::function<void(db::Connection&)> job) {
    message_->setText(tr("Saving…"));
    context_.worker.request<Done>(
        this,
        [job = std::move(job)](db::Connection& c) {
            job(c);
            return Done{};
        },
        [this, done_text](DbResult<Done> r) {
            message_->setText(r.ok() ? done_text : tr("Not done: %1").arg(r.error));
            if (r.ok()) {
                password_->clear();
                repeat_->clear();
                context_.worker.announce(DatabaseWorker::Change::Audit, 0);
                refresh();
            }
            emit changed(r.ok());
        });
}

void AccountsDialog::addAccount() {
    const QString name = user_->text().trimmed();
    const QString display = display_->text().trimmed();
    if (name.isEmpty() || display.isEmpty()) {
        message_->setText(tr("Type the new account's user name and display name."));
        return;
    }
    if (!checkPassword(name) || !context_.user.signedIn()) return;
    const auto role = static_cast<accounts::Role>(role_->currentData().toInt());
    const accounts::PasswordCost cost = context_.password_cost;
    change(tr("Account %1 added.").arg(name),
           [by = context_.user.actor(), n = name.toStdString(), d = display.toStdString(), role,
            p = password_->text().toStdString(),
            cost](db::Connection& c) { accountService(c, cost).addAccount(by, n, d, role, p); });
}

void AccountsDialog::setPassword() {
    const QString name = selectedUser();
    if (name.isEmpty()) {
        message_->setText(tr("Select the account in the table first."));
        return;
    }
    if (!checkPassword(name) || !context_.user.signedIn()) return;
    const accounts::PasswordCost cost = context_.password_cost;
    change(tr("New password set for %1.").arg(name),
           [by = context_.user.actor(), n = name.toStdString(), p = password_->text().toStdString(),
            cost](db::Connection& c) { accountService(c, cost).changePassword(by, n, p); });
}

void AccountsDialog::disableSelected() {
    const QString name = selectedUser();
    if (name.isEmpty()) {
        message_->setText(tr("Select the account in the table first."));
        return;
    }
    if (!context_.user.signedIn()) return;
    const accounts::PasswordCost cost = context_.password_cost;
    change(tr("Account %1 disabled.").arg(name),
           [by = context_.user.actor(), n = name.toStdString(), cost](db::Connection& c) {
               accountService(c, cost).disable(by, n);
           });
}

}  // namespace exo::ui
