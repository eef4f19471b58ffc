#pragma once
// Why the account service refuses a name, a password or an account change, as data: a code
// with its figures. The GUI words each code through tr() (ui/app/account_text); the CLI and
// the logs print describe()'s English, which is also the exception's what().
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace exo::accounts {

enum class AccountProblemCode {
    PasswordTooShort,    // count: the characters it has; limit: the characters it needs
    PasswordIsUserName,  // the password is the user name (in any case)
    UserNameForm,        // not 1 to limit (32) of letters, digits, '.', '-', '_'
    UserNameReserved,    // the "before accounts" pseudo-user's name
    UserNameTaken,       // an account has that name already
    NoSuchAccount,       // no account has that name
    DisableOwnAccount,   // an administrator disabling their own account
    FirstAdminExists,    // the first administrator was created already (maybe meanwhile)
};

struct AccountProblem {
    AccountProblemCode code = AccountProblemCode::NoSuchAccount;
    std::string user_name{};  // the name concerned (empty where none is)
    std::size_t count = 0;
    std::size_t limit = 0;

    bool operator==(const AccountProblem&) const = default;
};

// "the password has 6 characters: it needs at least 10"
std::string describe(const AccountProblem& problem);

// Thrown for bad input to the account service (a std::invalid_argument, as before the codes):
// its problems as data, what() their English joined by "; ".
class AccountRefused : public std::invalid_argument {
  public:
    explicit AccountRefused(std::vector<AccountProblem> problems);
    const std::vector<AccountProblem>& problems() const noexcept { return problems_; }

  private:
    std::vector<AccountProblem> problems_;
};

}  // namespace exo::accounts
