#include "ui/app/accounts/account_text.h"

#include <QDateTime>
#include <QLocale>

#include "services/accounts/password_policy.h"

namespace exo::ui {

QString AccountText::role(accounts::Role role) {
    switch (role) {
        case accounts::Role::Admin:
            return tr("administrator");
        case accounts::Role::Therapist:
            return tr("therapist");
    }
    return tr("therapist");
}

QString AccountText::who(const accounts::Actor& actor) {
    return tr("%1 (%2)").arg(QString::fromStdString(actor.display_name), role(actor.role));
}

QString AccountText::clockTime(std::chrono::system_clock::time_point t) {
    const QDateTime at = QDateTime::fromMSecsSinceEpoch(
        std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count());
    return QLocale().toString(at.toLocalTime().time(), QLocale::ShortFormat);
}

QString AccountText::login(const accounts::LoginResult& result) {
    switch (result.outcome) {
        case accounts::LoginOutcome::Ok:
            return {};
        case accounts::LoginOutcome::WrongPassword:
        case accounts::LoginOutcome::UnknownUser:
            return tr("The user name or the password is not right. Check them and try again.");
        case accounts::LoginOutcome::LockedOut: {
            if (!result.locked_until)
                return tr("Too many wrong passwords: this account is locked for a few minutes.");
            if (result.minutes_left <= 0)
                return tr("Too many wrong passwords: this account is locked until %1.")
                    .arg(clockTime(*result.locked_until));
            if (result.minutes_left == 1)
                return tr("Too many wrong passwords: this account is locked for 1 more minute, "
                          "until %1.")
                    .arg(clockTime(*result.locked_until));
            return tr("Too many wrong passwords: this account is locked for %1 more minutes, "
                      "until %2.")
                .arg(result.minutes_left)
                .arg(clockTime(*result.locked_until));
        }
        case accounts::LoginOutcome::Disabled:
            return tr("This account is disabled. Ask an administrator.");
    }
    return tr("The login was refused.");
}

QStringList AccountText::passwordProblems(const QString& user_name, const QString& password) {
    // The policy (services/accounts) decides; its codes are put in words here.
    return problems(accounts::passwordProblems(user_name.toStdString(), password.toStdString()));
}

QString AccountText::problem(const accounts::AccountProblem& p) {
    const QString name = QString::fromStdString(p.user_name);
    switch (p.code) {
        case accounts::AccountProblemCode::PasswordTooShort:
            return tr("The password is too short: it needs at least %1 characters (it has %2).")
                .arg(p.limit)
                .arg(p.count);
        case accounts::AccountProblemCode::PasswordIsUserName:
            return tr("The password must not be the user name.");
        case accounts::AccountProblemCode::UserNameForm:
            return tr("The user name “%1” cannot be used: give 1 to %2 letters, digits, dots, "
                      "hyphens or underscores, without spaces.")
                .arg(name)
                .arg(p.limit);
        case accounts::AccountProblemCode::UserNameReserved:
            return tr("The user name “%1” is kept for the sessions from before accounts: "
                      "choose another.")
                .arg(name);
        case accounts::AccountProblemCode::UserNameTaken:
            return tr("An account named “%1” exists already: choose another user name.").arg(name);
        case accounts::AccountProblemCode::NoSuchAccount:
            return tr("There is no account named “%1”.").arg(name);
        case accounts::AccountProblemCode::DisableOwnAccount:
            return tr("You cannot disable your own account: another administrator can.");
        case accounts::AccountProblemCode::FirstAdminExists:
            return tr(
                "The first administrator exists already (perhaps created meanwhile from "
                "another window): log in; an administrator adds the next accounts.");
    }
    return QString::fromStdString(accounts::describe(p));  // a code with no words yet
}

QStringList AccountText::problems(const std::vector<accounts::AccountProblem>& problems) {
    QStringList words;
    for (const accounts::AccountProblem& p : problems) words << problem(p);
    return words;
}

QString AccountText::needsRole(accounts::Permission permission) {
    return tr("Needs the %1 role").arg(role(accounts::requiredRole(permission)));
}

QString AccountText::refused(accounts::Permission permission) {
    return tr("Refused: this needs the %1 role. Ask an administrator.")
        .arg(role(accounts::requiredRole(permission)));
}

}  // namespace exo::ui
