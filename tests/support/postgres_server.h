#pragma once
// A real PostgreSQL server for the tests, started in a temporary folder: initdb and
// pg_ctl (Debian's postgresql package, /usr/lib/postgresql/15/bin or PATH), listening on
// a Unix socket in that folder only (no TCP port to clash with), run as `nobody` when the
// tests run as root (CI does: the server refuses root). One server per test process,
// stopped and removed at exit; each test gets a database of its own on it.
#include <memory>
#include <string>

namespace exo::test {

class PostgresServer {
  public:
    // The server of this process, started on first use. nullptr with `why_not` set when
    // the server's programs are not installed (the caller skips, saying so); any other
    // failure to start (initdb or pg_ctl failing) throws std::runtime_error with its log.
    static PostgresServer* shared(std::string& why_not);

    // A new, empty database on the server; its libpq URI
    // ("postgresql:///NAME?host=SOCKET_DIR&user=exorehab").
    std::string createDatabase();
    // The URI of a database that does not exist on this server (for error tests).
    std::string uriOf(const std::string& database) const;
    const std::string& socketDir() const { return dir_; }
    // Stops the server (pg_ctl stop -m fast: every connection is closed) and starts it again
    // on the same folder and databases, for the tests of a lost connection. Throw
    // std::runtime_error with the log when pg_ctl fails.
    void stop();
    void start();
    bool running() const { return started_; }

    ~PostgresServer();
    PostgresServer(const PostgresServer&) = delete;
    PostgresServer& operator=(const PostgresServer&) = delete;

  private:
    PostgresServer() = default;
    void create(const std::string& bin_dir);

    std::string dir_;
    std::string pg_ctl_;
    bool started_ = false;
    int databases_ = 0;
};

}  // namespace exo::test
