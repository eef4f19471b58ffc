#pragma once
// Reading a password: one line from a file descriptor (scripts: --password-fd N), or from
// the terminal with the echo off. Never from the command line, never printed.
#include <string>

namespace exo::cli {

// One line from `fd` (without its newline), read a byte at a time so that a second
// password on the same descriptor stays for the next call. Throws std::runtime_error naming
// the descriptor when it cannot be read or is empty.
std::string readPasswordFromFd(int fd);
// Asks on the terminal (stdin) with `prompt` on stderr, echo off. Throws std::runtime_error
// saying to use `fd_option` when stdin is no terminal (so a CI run never waits on a prompt).
std::string readPasswordFromTerminal(const std::string& prompt, const std::string& fd_option);
// From `fd` when >= 0, else from the terminal.
std::string readPassword(int fd, const std::string& prompt, const std::string& fd_option);

}  // namespace exo::cli
