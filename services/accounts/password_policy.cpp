#include "services/accounts/password_policy.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <fmt/format.h>

namespace exo::accounts {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return s;
}

}  // namespace

std::vector<std::string> passwordProblems(const std::string& user_name,
                                          const std::string& password) {
    std::vector<std::string> problems;
    if (password.size() < kMinPasswordLength) {
        problems.push_back(fmt::format("the password has {} character{}: it needs at least {}",
                                       password.size(), password.size() == 1 ? "" : "s",
                                       kMinPasswordLength));
    }
    if (!user_name.empty() && lower(password) == lower(user_name)) {
        problems.push_back("the password is the user name: choose another");
    }
    return problems;
}

void checkPassword(const std::string& user_name, const std::string& password) {
    const auto problems = passwordProblems(user_name, password);
    if (problems.empty()) return;
    throw std::invalid_argument(fmt::format("{}", fmt::join(problems, "; ")));
}

}  // namespace exo::accounts
