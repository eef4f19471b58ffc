#pragma once
// One test source, two engines: a value-parameterised fixture whose tests run on an SQLite
// file in a fresh folder and on a fresh database of the tests' own PostgreSQL server
// (tests/support/postgres_server.h), skipped with the reason when the server's programs
// are missing. The Postgres instances carry the CTest label `server` (CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "db_test_support.h"
#include "tests/support/postgres_server.h"

namespace exo::db::test {

enum class Engine { Sqlite, Postgres };

inline std::string engineName(const ::testing::TestParamInfo<Engine>& info) {
    return info.param == Engine::Sqlite ? "Sqlite" : "Postgres";
}

// A new database on the tests' own server, its URI in `location`, this station's data folder
// (its witness of the audit chain, its rescue files) in `dir`; nullptr with `why_not` set when
// the server's programs are missing.
inline exo::test::PostgresServer* freshServerDatabase(const TempDir& dir, std::string& location,
                                                      std::string& why_not) {
    exo::test::PostgresServer* server = exo::test::PostgresServer::shared(why_not);
    if (!server) return nullptr;
    location = server->createDatabase();
    ::setenv("XDG_DATA_HOME", dir.file("data").c_str(), 1);
    return server;
}

class OnEachEngine : public ::testing::TestWithParam<Engine> {
  protected:
    void SetUp() override {
        if (GetParam() == Engine::Sqlite) {
            location_ = dir_.file("db.sqlite");
            return;
        }
        std::string why_not;
        server_ = freshServerDatabase(dir_, location_, why_not);
        if (!server_) GTEST_SKIP() << why_not;
    }
    // A file path or a libpq URI, where no database of ours is yet.
    const std::string& location() const { return location_; }
    bool onServer() const { return GetParam() == Engine::Postgres; }
    exo::test::PostgresServer* server() const { return server_; }

  private:
    TempDir dir_;
    exo::test::PostgresServer* server_ = nullptr;
    std::string location_;
};

}  // namespace exo::db::test

// Runs the suite SUITE (a class derived from OnEachEngine) on both engines.
#define EXO_ON_EACH_ENGINE(SUITE)                                                              \
    INSTANTIATE_TEST_SUITE_P(                                                                  \
        Engines, SUITE,                                                                        \
        ::testing::Values(::exo::db::test::Engine::Sqlite, ::exo::db::test::Engine::Postgres), \
        ::exo::db::test::engineName)

namespace exo::db::test {

// For what only a server has (several stations, roles, advisory locks): a fresh database on
// the tests' own server, skipped with the reason when the server's programs are missing.
// Suites derived from it are named ...OnServer (CTest's label `server`, CMakeLists.txt).
class OnServer : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string why_not;
        server_ = freshServerDatabase(dir_, location_, why_not);
        if (!server_) GTEST_SKIP() << why_not;
    }
    const std::string& location() const { return location_; }
    const TempDir& dir() const { return dir_; }
    exo::test::PostgresServer& server() const { return *server_; }
    // The server's superuser, on its maintenance database.
    std::string superuserUri() const { return server_->uriOf("postgres"); }

  private:
    TempDir dir_;
    exo::test::PostgresServer* server_ = nullptr;
    std::string location_;
};

}  // namespace exo::db::test
