#pragma once
// The ids a test verifies, written as a one-line tag right above the test (other comment
// lines may sit between the tag and the test):
//
//     // verifies: RC-12 REQ-3
//     TEST(SafetySupervisor, EachLimitTripsWithItsCodeAndValues) {      GoogleTest
//     void SessionPageTests::escapeKeyAbortsWithZeroTorqueFromTheNextCycle() {   Qt Test
//
//     # verifies: RC-8
//     run_estop)                                  a case of a tests/cli script
//
// A tag in the test's own file, not in CMake, so that one line per test is all an edit
// adds and two people changing the same suite do not touch the same lines.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/safety/problem.h"

namespace exo::safety {

enum class TestKind {
    GTest,     // name "Suite.Name"
    QtTest,    // name "Class::function"
    ShellCase  // name the case label, given to the script by its CTest test
};

struct TaggedTest {
    std::string file;            // as shown, relative to the repository
    std::filesystem::path path;  // to open and to match against the build's commands
    int line = 0;                // the test's definition
    TestKind kind = TestKind::GTest;
    std::string name;
    std::vector<std::string> ids;
    std::string label() const;  // "Suite.Name", "Class::function()", "cli_test.sh case"
};

// The tags of one file's text; .sh files take '#' tags and case labels, others C++.
void scanTags(const std::string& text, const std::filesystem::path& path, const std::string& shown,
              std::vector<TaggedTest>& tests, Problems& problems);

// Every .cpp, .h and .sh file under `dir`, shown relative to `root`.
std::vector<TaggedTest> scanTagsUnder(const std::filesystem::path& root,
                                      const std::filesystem::path& dir, Problems& problems);

}  // namespace exo::safety
