// The risk file's documents: read strictly, and checked for consistency before any test.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/safety/trace_fixture.h"
#include "tools/safety/safety_file_check.h"
#include "tools/safety/safety_file_loader.h"

namespace exo::safety {
namespace {

const char* kPolicy = R"(severity: [negligible, minor, serious, critical, catastrophic]
probability: [improbable, remote, occasional, probable, frequent]
acceptability: [AAAAR, AAARU, AARUU, ARUUU, RRUUU]
)";

const char* kHazards = R"(hazards:
  - id: HAZ-1
    title: A runaway
    hazard: torque
    sequence: [a defect]
    situation: the arm moves
    harm: a sprain
    severity: 4
    probability_before: 4
    probability_after: 1
)";

const char* kControls = R"(controls:
  - id: RC-1
    title: A limit
    kind: protective measure
    description: trips
    hazards: [HAZ-1]
    where: [tools/safety]
    status: implemented
  - id: RC-2
    title: Homing
    kind: protective measure
    description: later
    hazards: [HAZ-1]
    where: [hal/not_yet.cpp]
    status: planned
    issue: 26
)";

bool mentions(const Problems& problems, const std::string& what) {
    return std::any_of(problems.begin(), problems.end(),
                       [&](const Problem& p) { return p.text().find(what) != std::string::npos; });
}

std::string allOf(const Problems& problems) {
    std::string text;
    for (const auto& p : problems) text += p.text() + "\n";
    return text;
}

SafetyFile load(const std::string& hazards, const std::string& controls, Problems& problems) {
    SafetyFile file;
    loadPolicy(kPolicy, "risk-policy.yaml", file, problems);
    loadHazards(hazards, "hazards.yaml", file, problems);
    loadControls(controls, "risk-controls.yaml", file, problems);
    return file;
}

TEST(SafetyFile, AConsistentFileHasNoProblem) {
    Problems problems;
    const SafetyFile file = load(kHazards, kControls, problems);
    checkSafetyFile(file, EXOREHAB_SOURCE_DIR, problems);
    EXPECT_TRUE(problems.empty()) << allOf(problems);
    ASSERT_EQ(file.controls.size(), 2u);
    EXPECT_EQ(file.controls[1].status, Status::Planned);
    EXPECT_EQ(file.controls[1].issue, 26);
    EXPECT_EQ(file.hazards[0].at.text(), "hazards.yaml:2");
    EXPECT_EQ(file.policy.judge(4, 1), 'A');
    EXPECT_EQ(file.policy.judge(4, 2), 'R');
}

TEST(SafetyFile, UnknownAndMissingKeysAreNamedWithTheirLine) {
    Problems problems;
    std::string hazards = kHazards;
    hazards.replace(hazards.find("    harm: a sprain\n"), 19, "    harms: a sprain\n");
    load(hazards, kControls, problems);
    EXPECT_TRUE(mentions(problems, "hazards.yaml:7: unknown key 'harms'")) << allOf(problems);
    EXPECT_TRUE(mentions(problems, "hazards.yaml:2: missing 'harm'")) << allOf(problems);
}

TEST(SafetyFile, ALevelOutOfTheScaleIsRefused) {
    Problems problems;
    std::string hazards = kHazards;
    hazards.replace(hazards.find("severity: 4"), 11, "severity: 7");
    load(hazards, kControls, problems);
    EXPECT_TRUE(mentions(problems, "'severity' must be a level from 1 to 5")) << allOf(problems);
}

TEST(SafetyFile, APlannedControlNamesItsIssue) {
    Problems problems;
    std::string controls = kControls;
    controls.erase(controls.find("    issue: 26\n"));
    load(kHazards, controls, problems);
    EXPECT_TRUE(mentions(problems, "a planned entry names the issue")) << allOf(problems);
}

TEST(SafetyFile, ReferencesIdsAndPathsAreChecked) {
    Problems problems;
    SafetyFile file = load(kHazards, kControls, problems);
    file.hazards.push_back(test::hazard("HAZ-2"));            // no control answers it
    file.controls.push_back(test::control("RC-3", "HAZ-9"));  // no such hazard
    file.controls.back().where = {"core/no_such_file.cpp"};
    file.controls.push_back(test::control("RC-1", "HAZ-1"));  // a second RC-1
    file.controls.back().where = {"tools"};
    file.controls.push_back(test::control("RC-07", "HAZ-1"));
    file.controls.back().where = {"tools"};
    checkSafetyFile(file, EXOREHAB_SOURCE_DIR, problems);
    EXPECT_TRUE(mentions(problems, "HAZ-2 has no risk control")) << allOf(problems);
    EXPECT_TRUE(mentions(problems, "RC-3 names HAZ-9, which is no hazard")) << allOf(problems);
    EXPECT_TRUE(mentions(problems, "RC-3 names 'core/no_such_file.cpp', not in the tree"));
    EXPECT_TRUE(mentions(problems, "RC-1 is used twice"));
    EXPECT_TRUE(mentions(problems, "'RC-07' is not an id RC-n"));
}

TEST(SafetyFile, AResidualRiskMustBeAcceptableOrArgued) {
    Problems problems;
    SafetyFile file = load(kHazards, kControls, problems);
    file.hazards[0].probability_after = 3;  // critical and occasional: unacceptable
    file.hazards.push_back(test::hazard("HAZ-2"));
    file.hazards.back().severity = 4;
    file.hazards.back().probability_after = 2;  // R, and no residual argued
    file.hazards.push_back(test::hazard("HAZ-3"));
    file.hazards.back().probability_after = 5;  // more likely after the controls
    file.controls[0].hazards = {"HAZ-1", "HAZ-2", "HAZ-3"};
    checkSafetyFile(file, EXOREHAB_SOURCE_DIR, problems);
    EXPECT_TRUE(mentions(problems, "HAZ-1: the residual risk is unacceptable")) << allOf(problems);
    EXPECT_TRUE(mentions(problems, "HAZ-2: a residual risk to reduce as far as possible needs"));
    EXPECT_TRUE(mentions(problems, "HAZ-3: the controls make the harm more likely"));
}

// The repository's own risk file reads and holds together (its tests are checked after the
// whole run, by scripts/check-traceability.sh).
TEST(SafetyFile, TheRepositorysRiskFileIsConsistent) {
    Problems problems;
    const SafetyFile file =
        loadSafetyFile(std::string(EXOREHAB_SOURCE_DIR) + "/docs/safety", "docs/safety", problems);
    checkSafetyFile(file, EXOREHAB_SOURCE_DIR, problems);
    EXPECT_TRUE(problems.empty()) << allOf(problems);
    EXPECT_GE(file.hazards.size(), 18u);
    EXPECT_FALSE(file.controls.empty());
    EXPECT_FALSE(file.requirements.empty());
    EXPECT_FALSE(file.external.empty());
    EXPECT_FALSE(file.use_errors.empty());
}

}  // namespace
}  // namespace exo::safety
