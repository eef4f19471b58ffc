#include "services/accounts/password_policy.h"

#include <algorithm>
#include <cctype>

namespace exo::accounts {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return s;
}

// "é" is one character to the person typing it, two bytes in UTF-8.
std::size_t characters(const std::string& utf8) {
    return static_cast<std::size_t>(std::count_if(utf8.begin(), utf8.end(), [](char ch) {
        return (static_cast<unsigned char>(ch) & 0xC0) != 0x80;  // not a continuation byte
    }));
}

}  // namespace

std::vector<AccountProblem> passwordProblems(const std::string& user_name,
                                             const std::string& password) {
    std::vector<AccountProblem> problems;
    if (const std::size_t n = characters(password); n < kMinPasswordLength)
        problems.push_back(
            {AccountProblemCode::PasswordTooShort, user_name, n, kMinPasswordLength});
    if (!user_name.empty() && lower(password) == lower(user_name))
        problems.push_back({AccountProblemCode::PasswordIsUserName, user_name});
    return problems;
}

void checkPassword(const std::string& user_name, const std::string& password) {
    auto problems = passwordProblems(user_name, password);
    if (!problems.empty()) throw AccountRefused(std::move(problems));
}

}  // namespace exo::accounts
