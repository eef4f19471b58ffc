#pragma once
// The results of the ctest run that just happened: each CTest test's outcome from its JUnit
// file (`ctest --output-junit`, which knows a skip from a pass; LastTest.log does not), and
// its whole output from Testing/Temporary/LastTest.log (the JUnit file cuts a passing
// test's output at 1 KiB), where the Qt Test functions and the VM guest's GoogleTest tests
// report one line each.
#include <map>
#include <string>

#include "tools/safety/problem.h"

namespace exo::safety {

enum class Outcome { Passed, Failed, Skipped, NotRun };
const char* toString(Outcome outcome);

struct Result {
    Outcome outcome = Outcome::NotRun;
    std::string reason;  // why skipped, in the test's words
};

struct CtestRun {
    std::map<std::string, Result> results;
    std::map<std::string, std::string> outputs;
    std::string started;  // "Start testing: ..." of LastTest.log
};

CtestRun parseRun(const std::string& junit_xml, const std::string& last_test_log,
                  Problems& problems);

// One test reported inside an output: every line naming it (a typed, parameterized or
// data-driven test has several), any failure failing it; NotRun when no line names it.
Result gtestResultIn(const std::string& output, const std::string& suite_dot_name);
Result qtResultIn(const std::string& output, const std::string& class_and_function);

// Why a test was skipped, from its output: GoogleTest's message after "Skipped", a line
// "SKIPPED: ..." or "SKIP ...", else the last line.
std::string skipReason(const std::string& output);

}  // namespace exo::safety
