#pragma once
// What a new password must be: at least kMinPasswordLength characters, and not the user
// name (in any case).
#include <cstddef>
#include <string>
#include <vector>

#include "services/accounts/account_problem.h"

namespace exo::accounts {

inline constexpr std::size_t kMinPasswordLength = 10;

// Each problem as a code with its figures (too short: has 6, needs 10); empty when the
// password is acceptable. Characters are counted as UTF-8 code points, not bytes.
std::vector<AccountProblem> passwordProblems(const std::string& user_name,
                                             const std::string& password);

// Throws AccountRefused with the problems, when there are any.
void checkPassword(const std::string& user_name, const std::string& password);

}  // namespace exo::accounts
