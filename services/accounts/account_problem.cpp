#include "services/accounts/account_problem.h"

#include <fmt/format.h>

namespace exo::accounts {
namespace {

std::string joined(const std::vector<AccountProblem>& problems) {
    std::string out;
    for (const AccountProblem& p : problems) out += (out.empty() ? "" : "; ") + describe(p);
    return out;
}

}  // namespace

std::string describe(const AccountProblem& p) {
    using C = AccountProblemCode;
    switch (p.code) {
        case C::PasswordTooShort:
            return fmt::format("the password has {} character{}: it needs at least {}", p.count,
                               p.count == 1 ? "" : "s", p.limit);
        case C::PasswordIsUserName:
            return "the password is the user name: choose another";
        case C::UserNameForm:
            return fmt::format("user name '{}': give 1 to {} letters, digits, '.', '-' or '_'",
                               p.user_name, p.limit);
        case C::UserNameReserved:
            return fmt::format(
                "user name '{}' is reserved for sessions from before accounts: choose another",
                p.user_name);
        case C::UserNameTaken:
            return fmt::format("an account named '{}' exists already: choose another name",
                               p.user_name);
        case C::NoSuchAccount:
            return fmt::format("there is no account '{}'", p.user_name);
        case C::DisableOwnAccount:
            return "an administrator cannot disable their own account";
        case C::FirstAdminExists:
            return "the first administrator exists already: an administrator adds the next "
                   "accounts";
    }
    return "the account service refused this";
}

AccountRefused::AccountRefused(std::vector<AccountProblem> problems)
    : std::invalid_argument(joined(problems)), problems_(std::move(problems)) {}

}  // namespace exo::accounts
