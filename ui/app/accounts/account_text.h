#pragma once
// Accounts in the user's words: roles, who is logged in, the answer to a login, what a new
// password lacks, why the service refused a name or an account change, and a refusal for
// the role. The layers below give these as data (enums, times, problem codes with their
// figures); the words are here, through tr().
#include <chrono>
#include <string>
#include <vector>

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include "services/accounts/account_service.h"

namespace exo::ui {

class AccountText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::AccountText)
  public:
    static QString role(accounts::Role role);
    // "Anna Martin (therapist)"
    static QString who(const accounts::Actor& actor);
    // A lock-out's end in local time, the locale's short format ("14:05").
    static QString clockTime(std::chrono::system_clock::time_point t);
    // Empty when Ok. Never says whether the name or the password was wrong.
    static QString login(const accounts::LoginResult& result);
    // What the new password lacks, one line each; empty when the policy accepts it.
    static QStringList passwordProblems(const QString& user_name, const QString& password);
    // One refusal of the account service (services/accounts/account_problem.h), a sentence.
    static QString problem(const accounts::AccountProblem& problem);
    static QStringList problems(const std::vector<accounts::AccountProblem>& problems);
    // The tooltip of what the role may not do: "Needs the administrator role".
    static QString needsRole(accounts::Permission permission);
    // A refusal from below (PermissionDenied) in plain words.
    static QString refused(accounts::Permission permission);
};

}  // namespace exo::ui
