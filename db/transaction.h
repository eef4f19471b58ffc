#pragma once
// BEGIN IMMEDIATE ... COMMIT, rolled back when left without commit() (an exception).
// IMMEDIATE takes the write lock up front, so a busy file fails at BEGIN, not halfway.
// PostgreSQL has no IMMEDIATE (its writers lock rows, not the database): plain BEGIN.
// Inside another transaction it is a savepoint, so that an action and its audit row (or a
// repository's own transaction inside an audited edit) commit or roll back together.
// On a server, the outermost commit of a transaction that appended audit rows has the
// station keep the chain's new head (db/station_witness.h).
#include "db/connection.h"
#include "db/station_witness.h"

namespace exo::db {

class Transaction {
  public:
    explicit Transaction(Connection& connection)
        : connection_(connection), nested_(connection.inTransaction()) {
        connection_.exec(nested_                 ? "SAVEPOINT nested_transaction"
                         : connection.isServer() ? "BEGIN"
                                                 : "BEGIN IMMEDIATE");
    }
    ~Transaction() {
        if (!done_) {
            if (!nested_) connection_.takeAuditAppended();  // those rows are gone
            try {
                connection_.exec(nested_ ? "ROLLBACK TO nested_transaction; RELEASE "
                                           "nested_transaction"
                                         : "ROLLBACK");
            } catch (...) {  // SQLite may already have rolled back (SQLITE_FULL): nothing to undo
            }
        }
    }
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    void commit() {
        connection_.exec(nested_ ? "RELEASE nested_transaction" : "COMMIT");
        done_ = true;
        if (!nested_ && connection_.takeAuditAppended() && connection_.isServer()) {
            connection_.setWitnessProblem(keepStationWitness(connection_));
        }
    }

  private:
    Connection& connection_;
    bool nested_;
    bool done_ = false;
};

}  // namespace exo::db
