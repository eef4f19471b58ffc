#pragma once
// Which CTest tests run a tagged test: from `ctest --show-only=json-v1` (every test's
// command) and the build's compile_commands.json (which target each source file is built
// into). A GoogleTest test is its own CTest test (gtest_discover_tests); a Qt Test
// function, or a test inside the VM's guest binary, is reported in the output of the CTest
// test that runs its executable; a script's case is the CTest test that passes the case.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/safety/problem.h"
#include "tools/safety/test_tags.h"

namespace exo::safety {

struct CtestTest {
    std::string name;
    std::vector<std::string> command;
    std::vector<std::string> canonical_command;  // each argument as a canonical path
};

struct Inventory {
    std::vector<CtestTest> tests;
    std::map<std::string, std::set<std::string>> targets_of_source;  // canonical path -> targets
};

Inventory parseInventory(const std::string& ctest_json, const std::string& compile_commands,
                         Problems& problems);

// The CTest tests whose command runs the tagged test's executable or script.
std::vector<const CtestTest*> runnersOf(const Inventory& inventory, const TaggedTest& test);

// Whether a CTest test's name is the GoogleTest test "Suite.Name", also as an instance of
// a typed or value-parameterized test ("Prefix/Suite.Name/param", "Suite/Type.Name").
bool isGTestInstance(const std::string& ctest_name, const std::string& suite_dot_name);

}  // namespace exo::safety
