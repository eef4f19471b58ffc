#pragma once
// What the checker found wrong, with where: each one fails the check.
#include <string>
#include <vector>

namespace exo::safety {

struct Problem {
    std::string where;  // "file:line", or a test's name
    std::string what;
    std::string text() const { return where.empty() ? what : where + ": " + what; }
};

using Problems = std::vector<Problem>;

}  // namespace exo::safety
