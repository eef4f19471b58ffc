#pragma once
// What a new password must be: at least kMinPasswordLength characters, and not the user
// name (in any case).
#include <cstddef>
#include <string>
#include <vector>

namespace exo::accounts {

inline constexpr std::size_t kMinPasswordLength = 10;

// Each problem in plain English ("the password has 6 characters: it needs at least 10");
// empty when the password is acceptable.
std::vector<std::string> passwordProblems(const std::string& user_name,
                                          const std::string& password);

// Throws std::invalid_argument with the problems joined, when there are any.
void checkPassword(const std::string& user_name, const std::string& password);

}  // namespace exo::accounts
