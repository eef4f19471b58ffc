#pragma once
// BEGIN IMMEDIATE ... COMMIT, rolled back when left without commit() (an exception).
// IMMEDIATE takes the write lock up front, so a busy file fails at BEGIN, not halfway.
#include "db/connection.h"

namespace exo::db {

class Transaction {
  public:
    explicit Transaction(Connection& connection) : connection_(connection) {
        connection_.exec("BEGIN IMMEDIATE");
    }
    ~Transaction() {
        if (!done_) {
            try {
                connection_.exec("ROLLBACK");
            } catch (...) {  // SQLite may already have rolled back (SQLITE_FULL): nothing to undo
            }
        }
    }
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    void commit() {
        connection_.exec("COMMIT");
        done_ = true;
    }

  private:
    Connection& connection_;
    bool done_ = false;
};

}  // namespace exo::db
