#pragma once
// The guest tests' processes: start a program with its output to a file, wait for it,
// read and write small files, on CLOCK_MONOTONIC.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace exo::hal::test {

inline double monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline void sleepFor(double seconds) {
    const auto ns = static_cast<long>(seconds * 1e9);
    timespec ts{ns / 1'000'000'000L, ns % 1'000'000'000L};
    while (nanosleep(&ts, &ts) != 0) {
    }
}

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

// Starts `args` with stdout and stderr to `out`.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& out) {
    const pid_t pid = fork();
    if (pid == 0) {
        std::freopen(out.c_str(), "w", stdout);
        dup2(fileno(stdout), STDERR_FILENO);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        std::perror("execv");
        _exit(127);
    }
    return pid;
}

// Waits up to `timeout` s; the exit status, or -1 when still running.
inline int waitExit(pid_t pid, double timeout) {
    const double end = monotonicNow() + timeout;
    for (;;) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) return status;
        if (monotonicNow() > end) return -1;
        sleepFor(0.01);
    }
}

// True once `pid` has exited (not reaped: waitExit() still sees it).
inline bool hasExited(pid_t pid) {
    siginfo_t info{};
    return waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == pid;
}

}  // namespace exo::hal::test
