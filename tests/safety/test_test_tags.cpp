// The tags above the tests: what they name, and the mistakes that fail the check.
#include <gtest/gtest.h>

#include "tests/safety/trace_fixture.h"
#include "tools/safety/test_tags.h"

namespace exo::safety {
namespace {

using test::kTag;

std::vector<TaggedTest> scan(const std::string& file, const std::string& text, Problems& problems) {
    std::vector<TaggedTest> tests;
    scanTags(text, "/repo/" + file, file, tests, problems);
    return tests;
}

TEST(TestTags, EachKindOfTestWithItsIds) {
    Problems problems;
    const auto tests = scan("tests/a/test_a.cpp",
                            kTag +
                                " RC-1, REQ-2\n"
                                "// A comment about the test may follow the tag.\n"
                                "TEST_F(Fixture, DoesIt) {\n}\n" +
                                kTag + " RC-3\nTYPED_TEST(Contract, Holds) {}\n" + kTag +
                                " RC-4\nvoid PageTests::stopWorks() {\n}\n"
                                "class WordingTests : public QObject {\n"
                                "  private slots:\n" +
                                "    " + kTag + " RC-5\n    void inFrench() {}\n};\n",
                            problems);
    EXPECT_TRUE(problems.empty()) << problems[0].text();
    ASSERT_EQ(tests.size(), 4u);
    EXPECT_EQ(tests[0].name, "Fixture.DoesIt");
    EXPECT_EQ(tests[0].kind, TestKind::GTest);
    EXPECT_EQ(tests[0].ids, (std::vector<std::string>{"RC-1", "REQ-2"}));
    EXPECT_EQ(tests[0].line, 3);
    EXPECT_EQ(tests[1].name, "Contract.Holds");
    EXPECT_EQ(tests[2].name, "PageTests::stopWorks");
    EXPECT_EQ(tests[2].kind, TestKind::QtTest);
    EXPECT_EQ(tests[3].name, "WordingTests::inFrench");
    EXPECT_EQ(tests[3].label(), "WordingTests::inFrench()");
}

TEST(TestTags, AScriptsCaseLabels) {
    Problems problems;
    const auto tests = scan("tests/cli/run_test.sh",
                            "case $1 in\n# verifies: RC-8\nrun_estop)\n  run;;\n"
                            "# verifies: RC-9 RC-10\nrun_nan | run_inf)\n;;\nesac\n",
                            problems);
    EXPECT_TRUE(problems.empty());
    ASSERT_EQ(tests.size(), 3u);
    EXPECT_EQ(tests[0].name, "run_estop");
    EXPECT_EQ(tests[0].kind, TestKind::ShellCase);
    EXPECT_EQ(tests[0].label(), "run_test.sh run_estop");
    EXPECT_EQ(tests[1].name, "run_nan");
    EXPECT_EQ(tests[2].name, "run_inf");
    EXPECT_EQ(tests[2].ids, (std::vector<std::string>{"RC-9", "RC-10"}));
}

TEST(TestTags, ATagAboveNoTestIsAProblem) {
    Problems problems;
    scan("tests/a/test_b.cpp", kTag + " RC-1\nint helper() { return 1; }\n", problems);
    scan("tests/a/test_c.cpp", "TEST(A, B) {}\n" + kTag + " RC-1\n", problems);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].where, "tests/a/test_b.cpp:1");
    EXPECT_NE(problems[0].what.find("not right above a test"), std::string::npos);
    EXPECT_EQ(problems[1].where, "tests/a/test_c.cpp:2");
    EXPECT_NE(problems[1].what.find("above no test"), std::string::npos);
}

TEST(TestTags, ATokenThatIsNoIdOrAnEmptyTagIsAProblem) {
    Problems problems;
    scan("tests/a/test_d.cpp",
         kTag + " RC-1 the range\nTEST(A, B) {}\n" + kTag + "\nTEST(A, C) {}\n", problems);
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_NE(problems[0].what.find("'the' in a tag is not an id"), std::string::npos);
    EXPECT_NE(problems[2].what.find("a tag without an id"), std::string::npos);
}

TEST(TestTags, UntaggedTestsAreNotListed) {
    Problems problems;
    EXPECT_TRUE(
        scan("tests/a/test_e.cpp", "TEST(A, B) {}\n// verifies nothing\nTEST(A, C) {}\n", problems)
            .empty());
    EXPECT_TRUE(problems.empty());
}

}  // namespace
}  // namespace exo::safety
