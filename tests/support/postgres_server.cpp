#include "tests/support/postgres_server.h"

#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "db/connection.h"

namespace exo::test {
namespace {

namespace fs = std::filesystem;

// Where initdb and pg_ctl are: EXOREHAB_PG_BINDIR when set (only there), else Debian's
// folder of version 15, else PATH.
std::string findBinDir() {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("EXOREHAB_PG_BINDIR")) {
        candidates.emplace_back(env);  // set: that folder only
    } else {
        candidates.emplace_back("/usr/lib/postgresql/15/bin");
        std::stringstream in(std::getenv("PATH") ? std::getenv("PATH") : "");
        for (std::string dir; std::getline(in, dir, ':');) candidates.push_back(dir);
    }
    for (const auto& dir : candidates) {
        if (::access((dir + "/initdb").c_str(), X_OK) == 0 &&
            ::access((dir + "/pg_ctl").c_str(), X_OK) == 0) {
            return dir;
        }
    }
    return {};
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs argv (as `nobody` when we are root), its output appended to `log`; its exit status.
int run(std::vector<std::string> argv, const std::string& log) {
    if (::geteuid() == 0) {
        argv.insert(argv.begin(), {"/usr/sbin/runuser", "-u", "nobody", "--"});
    }
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
        }
        ::setenv("LC_ALL", "C", 1);
        std::vector<char*> args;
        for (auto& a : argv) args.push_back(a.data());
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

PostgresServer* PostgresServer::shared(std::string& why_not) {
    static std::unique_ptr<PostgresServer> server;
    static std::string missing;
    if (server) return server.get();
    if (!missing.empty()) {
        why_not = missing;
        return nullptr;
    }
    const std::string bin = findBinDir();
    if (bin.empty()) {
        missing =
            "no PostgreSQL server programs (initdb, pg_ctl) in EXOREHAB_PG_BINDIR (when set), "
            "else /usr/lib/postgresql/15/bin or PATH: install Debian's postgresql package "
            "(scripts/install-deps.sh) to run the server tests";
        why_not = missing;
        return nullptr;
    }
    if (::geteuid() == 0 && ::access("/usr/sbin/runuser", X_OK) != 0) {
        missing = "running as root without /usr/sbin/runuser to start PostgreSQL as nobody";
        why_not = missing;
        return nullptr;
    }
    server.reset(new PostgresServer());
    try {
        server->create(bin);
    } catch (...) {
        server.reset();
        throw;
    }
    return server.get();
}

void PostgresServer::create(const std::string& bin) {
    // Short: the socket's path must fit sockaddr_un (107 bytes).
    std::string pattern = "/tmp/exorehab-pg-XXXXXX";
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder");
    dir_ = pattern;
    pg_ctl_ = bin + "/pg_ctl";
    if (::geteuid() == 0) {
        const passwd* nobody = ::getpwnam("nobody");
        if (!nobody || ::chown(dir_.c_str(), nobody->pw_uid, nobody->pw_gid) != 0) {
            throw std::runtime_error("cannot give " + dir_ + " to the user nobody");
        }
    }
    const std::string log = dir_ + "/commands.log";
    const std::string data = dir_ + "/data";
    if (run({bin + "/initdb", "-D", data, "-U", "exorehab", "-A", "trust", "-E", "UTF8",
             "--locale=C", "--no-sync", "--no-instructions"},
            log) != 0) {
        throw std::runtime_error("initdb failed:\n" + readFile(log));
    }
    start();
}

void PostgresServer::start() {
    const std::string log = dir_ + "/commands.log";
    // Tests need no durability; a benchmark of commits does (EXOREHAB_PG_DURABLE=1: the
    // server's defaults, every commit flushed).
    const char* durable = std::getenv("EXOREHAB_PG_DURABLE");
    const bool fast = durable == nullptr || std::string(durable) != "1";
    const std::string options =
        "-k " + dir_ + " -c listen_addresses='' -c max_connections=30" +
        (fast ? " -c fsync=off -c synchronous_commit=off -c full_page_writes=off" : "");
    if (run({pg_ctl_, "start", "-w", "-t", "60", "-D", dir_ + "/data", "-l", dir_ + "/server.log",
             "-o", options},
            log) != 0) {
        throw std::runtime_error("pg_ctl start failed:\n" + readFile(log) + "\nserver log:\n" +
                                 readFile(dir_ + "/server.log"));
    }
    started_ = true;
}

void PostgresServer::stop() {
    const std::string log = dir_ + "/commands.log";
    if (run({pg_ctl_, "stop", "-w", "-t", "60", "-m", "fast", "-D", dir_ + "/data"}, log) != 0) {
        throw std::runtime_error("pg_ctl stop failed:\n" + readFile(log));
    }
    started_ = false;
}

std::string PostgresServer::uriOf(const std::string& database) const {
    return "postgresql:///" + database + "?host=" + dir_ + "&user=exorehab";
}

std::string PostgresServer::createDatabase() {
    const std::string name = "exorehab_" + std::to_string(++databases_);
    db::Connection admin(uriOf("postgres"), db::Connection::Mode::ReadWrite);
    admin.exec("CREATE DATABASE " + name);
    return uriOf(name);
}

PostgresServer::~PostgresServer() {
    if (started_) {
        run({pg_ctl_, "stop", "-w", "-m", "immediate", "-D", dir_ + "/data"},
            dir_ + "/commands.log");
    }
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
}

}  // namespace exo::test
