#include "ui/app/account_text.h"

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
            return tr("Too many wrong passwords: this account is locked until %1.")
                .arg(clockTime(*result.locked_until));
        }
        case accounts::LoginOutcome::Disabled:
            return tr("This account is disabled. Ask an administrator.");
    }
    return tr("The login was refused.");
}

QStringList AccountText::passwordProblems(const QString& user_name, const QString& password) {
    // The policy (services/accounts) decides; its rules are put in words here.
    const std::vector<std::string> problems =
        accounts::passwordProblems(user_name.toStdString(), password.toStdString());
    if (problems.empty()) return {};
    QStringList words;
    const auto minimum = static_cast<int>(accounts::kMinPasswordLength);
    if (password.size() < minimum)
        words << tr("The password is too short: it needs at least %1 characters (it has %2).")
                     .arg(minimum)
                     .arg(password.size());
    if (!user_name.isEmpty() && password.compare(user_name, Qt::CaseInsensitive) == 0)
        words << tr("The password must not be the user name.");
    // A rule of the policy that has no words here yet: its own (English) words.
    if (words.isEmpty())
        for (const std::string& p : problems) words << QString::fromStdString(p);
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
