// Reading a ctest run: outcomes from the JUnit file, outputs from LastTest.log, and the
// results reported inside an output (Qt Test functions, GoogleTest tests of the VM guest).
#include <gtest/gtest.h>

#include "tests/safety/trace_fixture.h"
#include "tools/safety/ctest_inventory.h"
#include "tools/safety/ctest_results.h"

namespace exo::safety {
namespace {

using test::CtestCase;

TEST(CtestRun, OutcomesComeFromTheJunitFileAndOutputsFromTheLog) {
    const std::vector<CtestCase> cases = {
        {"a.pass", "run", "line one\nline two\n"},
        {"a.fail", "fail", "boom\n"},
        {"a.skip", "notrun", "SKIPPED: no qemu\n"},
    };
    Problems problems;
    const CtestRun run = parseRun(test::junitOf(cases), test::lastTestLogOf(cases), problems);
    EXPECT_TRUE(problems.empty());
    EXPECT_EQ(run.results.at("a.pass").outcome, Outcome::Passed);
    EXPECT_EQ(run.results.at("a.fail").outcome, Outcome::Failed);
    EXPECT_EQ(run.results.at("a.skip").outcome, Outcome::Skipped);
    EXPECT_EQ(run.results.at("a.skip").reason, "no qemu");
    EXPECT_EQ(run.outputs.at("a.pass"), "line one\nline two\n");
    EXPECT_EQ(run.started, "Dec 24 11:34 UTC");
}

TEST(CtestRun, FilesOfDifferentRunsAreAProblem) {
    Problems problems;
    parseRun(test::junitOf({{"a", "run", ""}, {"b", "run", ""}}),
             test::lastTestLogOf({{"a", "run", ""}, {"c", "run", ""}}), problems);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].where, "b");
    EXPECT_NE(problems[0].what.find("different runs"), std::string::npos);
    EXPECT_EQ(problems[1].where, "c");
}

TEST(CtestRun, AnOutputWithoutItsLastNewlineEndsAtTheMarker) {
    Problems problems;
    const std::string log = "1/1 Test: t\nOutput:\n----\nno newline<end of output>\n";
    const CtestRun run = parseRun(test::junitOf({{"t", "run", ""}}), log, problems);
    EXPECT_EQ(run.outputs.at("t"), "no newline");
}

TEST(SkipReason, GoogleTestsMessageAScriptsLineOrTheLastLine) {
    EXPECT_EQ(skipReason("[ RUN      ] A.b\nx.cpp:3: Skipped\nno kernel CAN here\n"
                         "[  SKIPPED ] A.b (0 ms)\n"),
              "no kernel CAN here");
    EXPECT_EQ(skipReason("VM: ...\nSKIPPED: static busybox not found\n"),
              "static busybox not found");
    EXPECT_EQ(skipReason("starting\nthe server is missing\n\n"), "the server is missing");
    EXPECT_EQ(skipReason(""), "no reason given");
}

TEST(ReportedResults, GoogleTestLinesOfEveryInstanceOfATest) {
    const std::string out =
        "[       OK ] EachFault/FaultReaction.SafeStateWithinThreePeriods/bus_off (3 ms)\n"
        "[  FAILED  ] EachFault/FaultReaction.SafeStateWithinThreePeriods/encoder_jump (2 ms)\n"
        "[       OK ] Guest.Other (1 ms)\n";
    EXPECT_EQ(gtestResultIn(out, "FaultReaction.SafeStateWithinThreePeriods").outcome,
              Outcome::Failed);
    EXPECT_EQ(gtestResultIn(out, "Guest.Other").outcome, Outcome::Passed);
    EXPECT_EQ(gtestResultIn(out, "Guest.Missing").outcome, Outcome::NotRun);
    EXPECT_EQ(gtestResultIn("[  SKIPPED ] G.s (0 ms)\n", "G.s").outcome, Outcome::Skipped);
}

TEST(ReportedResults, QtTestLinesWithDataRows) {
    const std::string out =
        "PASS   : exo::ui::test::WordingTests::inFrench(fr)\n"
        "PASS   : exo::ui::test::WordingTests::inFrench(en)\n"
        "PASS   : exo::ui::test::OtherWordingTests::known()\n"
        "SKIP   : WordingTests::withAServer() no PostgreSQL here\n"
        "   Loc: [test.cpp(12)]\n"
        "XPASS  : WordingTests::known() unexpected\n";
    EXPECT_EQ(qtResultIn(out, "WordingTests::inFrench").outcome, Outcome::Passed);
    const Result skipped = qtResultIn(out, "WordingTests::withAServer");
    EXPECT_EQ(skipped.outcome, Outcome::Skipped);
    EXPECT_EQ(skipped.reason, "no PostgreSQL here");
    EXPECT_EQ(qtResultIn(out, "WordingTests::known").outcome, Outcome::Failed);
    EXPECT_EQ(qtResultIn(out, "WordingTests::in").outcome, Outcome::NotRun);
}

TEST(GTestNames, TypedAndParameterizedInstancesAreTheTest) {
    EXPECT_TRUE(isGTestInstance("Suite.Name", "Suite.Name"));
    EXPECT_TRUE(
        isGTestInstance("EachFault/FaultReaction.SafeState/bus_off", "FaultReaction.SafeState"));
    EXPECT_TRUE(isGTestInstance("HardwareContract/sim.TheFirstFaultIsKept",
                                "HardwareContract.TheFirstFaultIsKept"));
    EXPECT_TRUE(
        isGTestInstance("HardwareContract.TheFirstFaultIsKept<HardwareContract/"
                        "SimulatedExo.  # TypeParam = exo::hal::SimBackend>",
                        "HardwareContract.TheFirstFaultIsKept"));
    EXPECT_FALSE(isGTestInstance("Suite.NameLonger", "Suite.Name"));
    EXPECT_FALSE(isGTestInstance("OtherSuite.Name", "Suite.Name"));
}

}  // namespace
}  // namespace exo::safety
