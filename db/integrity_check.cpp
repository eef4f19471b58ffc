#include "db/integrity_check.h"

#include "db/statement.h"

namespace exo::db {

std::vector<std::string> integrityProblems(Connection& c) {
    std::vector<std::string> problems;
    Statement check = c.prepare("PRAGMA integrity_check");
    while (check.step()) {
        if (check.getText(0) != "ok") problems.push_back(check.getText(0));
    }
    return problems;
}

}  // namespace exo::db
