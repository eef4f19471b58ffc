// The traceability check on a small fixture: one hazard, a few controls, tagged tests of
// each kind (a GoogleTest test, a Qt Test function, a script's case, a test reported inside
// another CTest test's output) and a ctest run's results.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/safety/trace_fixture.h"
#include "tools/safety/trace_check.h"
#include "tools/safety/trace_matrix.h"

namespace exo::safety {
namespace {

using test::CtestCase;
using test::kTag;

const std::string kHalTests = "/repo/tests/hal/test_x.cpp";
const std::string kUiTests = "/repo/tests/ui/test_page.cpp";
const std::string kGuestTests = "/repo/tests/vm/guest_test.cpp";
const std::string kScript = "/repo/tests/cli/run_test.sh";

bool mentions(const Problems& problems, const std::string& where, const std::string& what) {
    return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) {
        return p.where.find(where) != std::string::npos && p.what.find(what) != std::string::npos;
    });
}

std::string allOf(const Problems& problems) {
    std::string text;
    for (const auto& p : problems) text += p.text() + "\n";
    return text;
}

// A fixture repository: its tagged sources, the CTest tests registered, and one run.
struct Fixture {
    SafetyFile file;
    std::vector<TaggedTest> tags;
    Inventory inventory;
    std::vector<CtestCase> run = {
        {"Limits.TripAtTheRange", "run", ""},
        {"Limits.TripAtTheSpeed", "run", ""},
        {"ui.page", "run",
         "PASS   : PageTests::initTestCase()\nPASS   : exo::ui::PageTests::stopWorks()\n"},
        {"cli.run_estop", "run", ""},
        {"vm.guest", "run", "[       OK ] Guest.StopsOnBusOff (12 ms)\n"},
    };
    Problems problems;

    Fixture() {
        file.hazards = {test::hazard("HAZ-1")};
        file.controls = {test::control("RC-1", "HAZ-1"), test::control("RC-2", "HAZ-1"),
                         test::control("RC-3", "HAZ-1")};
        Requirement r;
        r.id = "REQ-1";
        r.at = {"requirements.yaml", 1};
        file.requirements = {r};
        file.controls[0].requirements = {"REQ-1"};
        scan(kHalTests, kTag + " RC-1\nTEST(Limits, TripAtTheRange) {}\n" + kTag +
                            " RC-2\nTEST(Limits, TripAtTheSpeed) {}\n");
        scan(kUiTests, kTag + " RC-3\nvoid PageTests::stopWorks() {}\n");
        scan(kScript, "case $1 in\n# verifies: RC-3\nrun_estop)\n  ;;\nesac\n");
        scan(kGuestTests, kTag + " RC-1\nTEST(Guest, StopsOnBusOff) {}\n");
        inventory = parseInventory(
            test::ctestJsonOf(
                {{"Limits.TripAtTheRange",
                  {"/b/tests/hal/hal_tests", "--gtest_filter=Limits.TripAtTheRange"}},
                 {"Limits.TripAtTheSpeed",
                  {"/b/tests/hal/hal_tests", "--gtest_filter=Limits.TripAtTheSpeed"}},
                 {"ui.page", {"/b/tests/ui/ui_page_tests"}},
                 {"cli.run_estop", {"/usr/bin/bash", kScript, "run_estop", "/b/x"}},
                 {"vm.guest",
                  {"/usr/bin/bash", "/repo/tests/vm/run_vm_test.sh", "/b/tests/vm/guest_tests"}}}),
            test::compileCommandsOf({{kHalTests, "hal_tests"},
                                     {kUiTests, "ui_page_tests"},
                                     {kGuestTests, "guest_tests"}}),
            problems);
    }

    void scan(const std::string& path, const std::string& text) {
        scanTags(text, path, path.substr(6), tags, problems);
    }

    Trace check() {
        const CtestRun results = parseRun(test::junitOf(run), test::lastTestLogOf(run), problems);
        return traceTests(file, tags, inventory, results, problems);
    }

    CtestCase& caseNamed(const std::string& name) {
        return *std::find_if(run.begin(), run.end(), [&](const auto& c) { return c.name == name; });
    }
};

TEST(TraceCheck, EveryKindOfTestIsFoundAndAllPassed) {
    Fixture f;
    const Trace trace = f.check();
    EXPECT_TRUE(f.problems.empty()) << allOf(f.problems);
    ASSERT_EQ(trace.verdicts.size(), 5u);
    for (const auto& v : trace.verdicts) {
        EXPECT_EQ(v.result.outcome, Outcome::Passed) << v.test.label();
    }
    EXPECT_EQ(trace.coverage.at("RC-1").passed, 2);  // the hal test and the guest's
    EXPECT_EQ(trace.coverage.at("RC-3").verdict, "verified");
    // A requirement is verified through the controls that realise it.
    EXPECT_EQ(trace.coverage.at("REQ-1").passed, 2);
}

TEST(TraceCheck, AControlWithoutATestFails) {
    Fixture f;
    f.file.controls.push_back(test::control("RC-4", "HAZ-1"));
    f.check();
    EXPECT_TRUE(mentions(f.problems, "risk-controls.yaml", "RC-4 has no test"))
        << allOf(f.problems);
}

TEST(TraceCheck, ASafetyRequirementWithoutATestFails) {
    Fixture f;
    Requirement r;
    r.id = "REQ-2";
    r.at = {"requirements.yaml", 9};
    f.file.requirements.push_back(r);
    f.check();
    EXPECT_TRUE(mentions(f.problems, "requirements.yaml:9", "REQ-2 has no test"))
        << allOf(f.problems);
}

TEST(TraceCheck, APlannedControlNeedsNoTestYet) {
    Fixture f;
    f.file.controls.push_back(test::control("RC-4", "HAZ-1", Status::Planned));
    const Trace trace = f.check();
    EXPECT_TRUE(f.problems.empty()) << allOf(f.problems);
    EXPECT_EQ(trace.coverage.at("RC-4").verdict, "planned");
}

TEST(TraceCheck, ATestNamingAnUnknownIdFails) {
    Fixture f;
    f.scan("/repo/tests/hal/test_y.cpp", kTag + " RC-1 RC-99\nTEST(Limits, TripAtTheRange) {}\n");
    f.check();
    EXPECT_TRUE(mentions(f.problems, "tests/hal/test_y.cpp:2", "names RC-99, an unknown id"))
        << allOf(f.problems);
}

TEST(TraceCheck, ATestNamingAHazardFails) {
    Fixture f;
    f.scan(kHalTests, kTag + " HAZ-1\nTEST(Limits, TripAtTheRange) {}\n");
    f.check();
    EXPECT_TRUE(mentions(f.problems, "test_x.cpp", "HAZ-1 is no risk control or requirement"))
        << allOf(f.problems);
}

TEST(TraceCheck, ATaggedTestThatFailedFails) {
    Fixture f;
    f.caseNamed("Limits.TripAtTheSpeed").status = "fail";
    const Trace trace = f.check();
    EXPECT_TRUE(mentions(f.problems, "Limits.TripAtTheSpeed", "failed in this run"))
        << allOf(f.problems);
    EXPECT_EQ(trace.coverage.at("RC-2").verdict, "FAILED");
}

TEST(TraceCheck, AQtFunctionThatFailedFailsThoughOthersPassed) {
    Fixture f;
    f.caseNamed("ui.page") = {"ui.page", "fail",
                              "PASS   : PageTests::initTestCase()\n"
                              "FAIL!  : PageTests::stopWorks() 'stopped' returned FALSE.\n"};
    f.check();
    EXPECT_TRUE(mentions(f.problems, "PageTests::stopWorks()", "failed in this run"))
        << allOf(f.problems);
}

TEST(TraceCheck, ASkippedTestThatLeavesAControlUntestedFails) {
    Fixture f;
    // RC-2's only test is skipped for a reason of the machine.
    f.caseNamed("Limits.TripAtTheSpeed") = {
        "Limits.TripAtTheSpeed", "notrun",
        "[ RUN      ] Limits.TripAtTheSpeed\ntest_x.cpp:4: Skipped\nno PostgreSQL server "
        "here\n[  SKIPPED ] Limits.TripAtTheSpeed (0 ms)\n"};
    const Trace trace = f.check();
    EXPECT_TRUE(mentions(f.problems, "risk-controls.yaml",
                         "RC-2 has no test that passed in this run (not run here: no "
                         "PostgreSQL server here)"))
        << allOf(f.problems);
    EXPECT_EQ(trace.coverage.at("RC-2").verdict, "not verified here");
}

TEST(TraceCheck, ASkippedTestIsNotRunHereAndPassesWhenAnotherVerifiesTheControl) {
    Fixture f;
    // The VM test skips without QEMU: RC-1 still has its hal test.
    f.caseNamed("vm.guest") = {"vm.guest", "notrun",
                               "SKIPPED: qemu-system-x86_64 not found (apt-get install "
                               "qemu-system-x86)\n"};
    const Trace trace = f.check();
    EXPECT_TRUE(f.problems.empty()) << allOf(f.problems);
    const auto& guest =
        *std::find_if(trace.verdicts.begin(), trace.verdicts.end(),
                      [](const auto& v) { return v.test.name == "Guest.StopsOnBusOff"; });
    EXPECT_EQ(guest.result.outcome, Outcome::Skipped);
    EXPECT_EQ(guest.result.reason,
              "qemu-system-x86_64 not found (apt-get install qemu-system-x86)");
    EXPECT_EQ(trace.coverage.at("RC-1").verdict, "verified");
    const std::string md = traceabilityMarkdown(f.file, trace, f.problems, {});
    EXPECT_NE(md.find("not run here: qemu-system-x86_64 not found"), std::string::npos) << md;
}

TEST(TraceCheck, ATestMissingFromTheRunFails) {
    Fixture f;
    f.run.erase(f.run.begin() + 1);  // ctest -R ran only some tests
    f.check();
    EXPECT_TRUE(mentions(f.problems, "Limits.TripAtTheSpeed", "not in this run's results"))
        << allOf(f.problems);
}

TEST(TraceCheck, ATaggedTestNoCtestTestRunsFails) {
    Fixture f;
    f.scan("/repo/tests/hal/test_unbuilt.cpp", kTag + " RC-1\nTEST(Unbuilt, Test) {}\n");
    f.check();
    EXPECT_TRUE(mentions(f.problems, "test_unbuilt.cpp:2", "no CTest test runs it"))
        << allOf(f.problems);
}

TEST(TraceCheck, ATaggedTestItsExecutablesCtestTestsLackFails) {
    Fixture f;
    f.inventory.tests.push_back(
        {"Limits.Other", {"/b/tests/hal/hal_tests", "--gtest_filter=Limits.Other"}, {}});
    f.scan(kHalTests, kTag + " RC-1\nTEST(Limits, Renamed) {}\n");
    f.check();
    EXPECT_TRUE(mentions(f.problems, "Limits.Renamed",
                         "its executable's CTest tests do not "
                         "include it"))
        << allOf(f.problems);
}

TEST(TraceCheck, ATaggedHelperThatReportsNoResultFails) {
    Fixture f;
    f.scan(kUiTests, kTag + " RC-3\nvoid PageTests::startSession() {}\n");
    f.check();
    EXPECT_TRUE(mentions(f.problems, "PageTests::startSession()", "reported no result"))
        << allOf(f.problems);
}

TEST(TraceCheck, TheMatrixNamesHazardControlTestAndResult) {
    Fixture f;
    const Trace trace = f.check();
    const std::string md = traceabilityMarkdown(f.file, trace, f.problems, {"now", "abc1234"});
    EXPECT_NE(md.find("**Check: passed**"), std::string::npos);
    EXPECT_NE(md.find("### HAZ-1 a hazard"), std::string::npos);
    EXPECT_NE(md.find("| RC-3 a control | implemented | `PageTests::stopWorks()` "
                      "(tests/ui/test_page.cpp:2) | passed |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("`run_test.sh run_estop`"), std::string::npos);
    EXPECT_NE(md.find("at commit abc1234"), std::string::npos);
}

}  // namespace
}  // namespace exo::safety
