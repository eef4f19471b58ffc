#pragma once
// Every failure of the persistence layer: a message saying what went wrong and on
// which file, plus SQLite's primary result code (SQLITE_FULL, SQLITE_IOERR, ...) when
// SQLite reported it, so callers can tell a full disk from a bad argument. On a server
// (db/pg_engine.cpp) it is the code nearest to the SQLSTATE, which the message names.
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/validation/validation_issue.h"

namespace exo::db {

// A message on one line: libpq's run over several (for a session's record and the screen).
inline std::string oneLine(std::string_view message) {
    std::string out;
    for (const char c : message) {
        const bool space = c == '\n' || c == '\t' || c == '\r' || c == ' ';
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

class DbError : public std::runtime_error {
  public:
    explicit DbError(const std::string& message, int sqlite_code = 0)
        : std::runtime_error(message), sqlite_code_(sqlite_code) {}
    // The primary result code (extended code & 0xff); 0 when not from SQLite.
    int sqliteCode() const noexcept { return sqlite_code_ & 0xff; }

  private:
    int sqlite_code_;
};

// Bad input to a repository (a subject's mass out of range, a duplicate name...):
// nothing was written. what() is English for the CLI; issues() says the same as data
// (empty for the few refusals that name no field, such as a bad rescue file).
class ValidationError : public std::invalid_argument {
  public:
    explicit ValidationError(const std::string& message) : std::invalid_argument(message) {}
    explicit ValidationError(ValidationIssues issues)
        : std::invalid_argument(issues.empty() ? std::string("invalid input")
                                               : issues.front().message),
          issues_(std::move(issues)) {}
    explicit ValidationError(ValidationIssue issue)
        : ValidationError(ValidationIssues{std::move(issue)}) {}
    const ValidationIssues& issues() const noexcept { return issues_; }

  private:
    ValidationIssues issues_;
};

}  // namespace exo::db
