// The simulated subject's file (issue 21): what it reads, and every error naming its key and file.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/config/subject_file.h"
#include "core/config/yaml_fields.h"

namespace exo {
namespace {

const char* kIssueExample = R"(subject:
  mass: 80
  height: 1.75
  passive:
    shoulder: {stiffness: 3.0, damping: 0.4, rest_angle: 0.2}
    elbow: {stiffness: 6.0, damping: 0.6, rest_angle: 1.2}
  reflex:
    elbow: {gain: 2.0, threshold_velocity: 0.8}
)";

SubjectSpec parse(const std::string& text) {
    return parseSubjectFile(YAML::Load(text), "subject.yaml");
}

// The error's message, or a failure when the text is accepted.
std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const ConfigError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
}

TEST(SubjectFile, ReadsTheIssuesExample) {
    const SubjectSpec s = parse(kIssueExample);
    ASSERT_TRUE(s.body.has_value());
    EXPECT_EQ(s.body->body_mass, 80.0);
    EXPECT_EQ(s.body->height, 1.75);
    EXPECT_EQ(s.impedance[0], (JointImpedanceSpec{3.0, 0.4, 0.2, 0.0, 0.0}));
    EXPECT_EQ(s.impedance[1], (JointImpedanceSpec{6.0, 0.6, 1.2, 2.0, 0.8}));
    EXPECT_EQ(s.label, "subject.yaml");
}

TEST(SubjectFile, LeftOutTermsAreZero) {
    const SubjectSpec s = parse("subject: {mass: 72, height: 1.69}\n");
    EXPECT_TRUE(s.impedance[0].isZero());
    EXPECT_TRUE(s.impedance[1].isZero());
}

// verifies: RC-39
TEST(SubjectFile, ErrorsNameTheKeyAndTheFile) {
    struct Case {
        const char* text;
        const char* expected;
    };
    const Case cases[] = {
        {"subject: {height: 1.75}\n", "'subject.mass' (kg) is required"},
        {"subject: {mass: 80}\n", "'subject.height' (m) is required"},
        {"subject: {mass: 80, height: 1.75, weight: 3}\n", "unknown key 'subject.weight'"},
        {"subjects: {mass: 80}\n", "expected a top-level 'subject:' map"},
        {"subject: {mass: heavy, height: 1.75}\n", "'subject.mass' must be a number"},
        {"subject: {mass: 500, height: 1.75}\n", "'subject.mass' must be between 20 and 250 kg"},
        {"subject: {mass: 80, height: 1.75, passive: {knee: {stiffness: 1}}}\n",
         "unknown key 'subject.passive.knee'"},
        {"subject: {mass: 80, height: 1.75, passive: {elbow: {stifness: 1}}}\n",
         "unknown key 'subject.passive.elbow.stifness'"},
        {"subject: {mass: 80, height: 1.75, passive: {elbow: {stiffness: -1}}}\n",
         "'subject.passive.elbow.stiffness' must be between 0 and 200 N m/rad (got -1)"},
        {"subject: {mass: 80, height: 1.75, passive: {shoulder: {damping: .nan}}}\n",
         "'subject.passive.shoulder.damping' must be between 0 and 20"},
        {"subject: {mass: 80, height: 1.75, passive: {elbow: {rest_angle: 5}}}\n",
         "'subject.passive.elbow.rest_angle' must be between"},
        {"subject: {mass: 80, height: 1.75, reflex: {elbow: {threshold_velocity: 0.8}}}\n",
         "'subject.reflex.elbow.gain' (N m s/rad) is required"},
        {"subject: {mass: 80, height: 1.75, reflex: {elbow: {gain: 2, threshold: 0.8}}}\n",
         "unknown key 'subject.reflex.elbow.threshold'"},
        {"subject: {mass: 80, height: 1.75, reflex: {elbow: {gain: 2, threshold_velocity: -1}}}\n",
         "'subject.reflex.elbow.threshold_velocity' must be between 0 and 10 rad/s"},
        {"subject: {mass: 80, height: 1.75, reflex: [1, 2]}\n",
         "'subject.reflex' must be a map of keys"},
    };
    for (const Case& c : cases) {
        const std::string message = errorOf(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << " -> " << message;
        EXPECT_EQ(message.rfind("subject.yaml:", 0), 0u) << message;
    }
}

TEST(SubjectFile, SubjectOptionTakesFilesAndTheBuiltInForms) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("exorehab-subject-" +
                       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".yaml");
    {
        std::ofstream out(path);
        out << kIssueExample;
    }
    const SubjectSpec s = parseSubjectOrFile(path.string());
    EXPECT_EQ(s.impedance[1].reflex_gain, 2.0);
    std::filesystem::remove(path);
    EXPECT_EQ(parseSubjectOrFile("s1").body->body_mass, 72.0);
    EXPECT_TRUE(parseSubjectOrFile("s1").impedance[1].isZero());
    try {
        parseSubjectOrFile("/nonexistent/patient.yaml");
        FAIL() << "a missing file accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/patient.yaml"), std::string::npos);
    }
}

}  // namespace
}  // namespace exo
