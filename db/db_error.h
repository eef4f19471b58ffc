#pragma once
// Every failure of the persistence layer: a message saying what went wrong and on
// which file, plus SQLite's primary result code (SQLITE_FULL, SQLITE_IOERR, ...) when
// SQLite reported it, so callers can tell a full disk from a bad argument.
#include <stdexcept>
#include <string>

namespace exo::db {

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
// nothing was written.
class ValidationError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace exo::db
