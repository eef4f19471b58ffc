#include "app/cli/password_input.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <termios.h>
#include <unistd.h>

namespace exo::cli {
namespace {

// One line from `fd`; false at the end of the input before any byte.
bool readLine(int fd, std::string& line) {
    line.clear();
    bool any = false;
    for (;;) {
        char ch = 0;
        const ssize_t n = ::read(fd, &ch, 1);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            throw std::runtime_error(fmt::format(
                "cannot read the password from file descriptor {}: {}", fd, std::strerror(errno)));
        }
        if (n == 0) return any;
        any = true;
        if (ch == '\n') break;
        line.push_back(ch);
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
}

// The terminal's echo off for its lifetime.
class EchoOff {
  public:
    explicit EchoOff(int fd) : fd_(fd) {
        if (::tcgetattr(fd_, &saved_) != 0) return;
        termios quiet = saved_;
        quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
        active_ = ::tcsetattr(fd_, TCSAFLUSH, &quiet) == 0;
    }
    ~EchoOff() {
        if (active_) ::tcsetattr(fd_, TCSAFLUSH, &saved_);
    }
    EchoOff(const EchoOff&) = delete;
    EchoOff& operator=(const EchoOff&) = delete;

  private:
    int fd_;
    termios saved_{};
    bool active_ = false;
};

}  // namespace

std::string readPasswordFromFd(int fd) {
    std::string line;
    if (!readLine(fd, line) || line.empty()) {
        throw std::runtime_error(
            fmt::format("file descriptor {} gave no password: write it there as one line", fd));
    }
    return line;
}

std::string readPasswordFromTerminal(const std::string& prompt, const std::string& fd_option) {
    if (::isatty(STDIN_FILENO) == 0) {
        throw std::runtime_error(fmt::format(
            "a password is needed and there is no terminal to ask it on: give {} N (a file "
            "descriptor with the password as one line)",
            fd_option));
    }
    fmt::print(stderr, "{}", prompt);
    std::fflush(stderr);
    std::string line;
    {
        EchoOff quiet(STDIN_FILENO);
        readLine(STDIN_FILENO, line);
    }
    fmt::print(stderr, "\n");
    if (line.empty()) throw std::runtime_error("no password given");
    return line;
}

std::string readPassword(int fd, const std::string& prompt, const std::string& fd_option) {
    return fd >= 0 ? readPasswordFromFd(fd) : readPasswordFromTerminal(prompt, fd_option);
}

}  // namespace exo::cli
