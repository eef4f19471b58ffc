#pragma once
// Small fixture inputs for the traceability check: a risk file, the texts of a ctest run's
// JUnit file and LastTest.log, ctest's test list and a compile database, as the real ones
// look. The tags are written through kTag so that no line of this file is itself a tag.
#include <string>
#include <utility>
#include <vector>

#include "tools/safety/safety_records.h"

namespace exo::safety::test {

inline const std::string kTag = std::string("// ") + "verifies:";

struct CtestCase {
    std::string name;
    std::string status;  // JUnit's: run, fail, notrun
    std::string output;
};

inline std::string junitOf(const std::vector<CtestCase>& cases) {
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"x\">\n";
    for (const auto& c : cases) {
        xml += "\t<testcase name=\"" + c.name + "\" classname=\"" + c.name + "\" time=\"0.1\" " +
               "status=\"" + c.status + "\">\n";
        if (c.status == "fail") xml += "\t\t<failure message=\"\"/>\n";
        if (c.status == "notrun") xml += "\t\t<skipped message=\"SKIP_RETURN_CODE=77\"/>\n";
        xml += "\t\t<system-out>...</system-out>\n\t</testcase>\n";
    }
    return xml + "</testsuite>\n";
}

inline std::string lastTestLogOf(const std::vector<CtestCase>& cases) {
    const std::string rule(58, '-');
    std::string log = "Start testing: Dec 24 11:34 UTC\n" + rule + "\n";
    int n = 0;
    for (const auto& c : cases) {
        const std::string index = std::to_string(++n) + "/" + std::to_string(cases.size());
        log += index + " Testing: " + c.name + "\n" + index + " Test: " + c.name +
               "\nCommand: \"x\"\nDirectory: /b\n\"" + c.name +
               "\" start time: Dec 24 11:34 UTC\nOutput:\n" + rule + "\n" + c.output +
               "<end of output>\nTest time =   0.01 sec\n" + rule + "\nTest Passed.\n" + rule +
               "\n\n";
    }
    return log + "End testing: Dec 24 11:34 UTC\n";
}

// {CTest name, its command}
inline std::string ctestJsonOf(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& tests) {
    std::string json = "{\"kind\": \"ctestInfo\", \"tests\": [";
    for (std::size_t i = 0; i < tests.size(); ++i) {
        json += std::string(i ? "," : "") + "{\"name\": \"" + tests[i].first + "\", \"command\": [";
        for (std::size_t j = 0; j < tests[i].second.size(); ++j) {
            json += std::string(j ? "," : "") + "\"" + tests[i].second[j] + "\"";
        }
        json += "]}";
    }
    return json + "]}";
}

// {source file, the target it is built into}
inline std::string compileCommandsOf(
    const std::vector<std::pair<std::string, std::string>>& sources) {
    std::string json = "[";
    for (std::size_t i = 0; i < sources.size(); ++i) {
        json += std::string(i ? "," : "") + "{\"directory\": \"/b\", \"file\": \"" +
                sources[i].first + "\", \"output\": \"tests/CMakeFiles/" + sources[i].second +
                ".dir/x.cpp.o\", \"command\": \"c++\"}";
    }
    return json + "]";
}

inline Hazard hazard(const std::string& id) {
    Hazard h;
    h.id = id;
    h.title = "a hazard";
    h.severity = 2;
    h.probability_before = 3;
    h.probability_after = 1;
    h.at = {"hazards.yaml", 1};
    return h;
}

inline RiskControl control(const std::string& id, const std::string& haz,
                           Status status = Status::Implemented) {
    RiskControl c;
    c.id = id;
    c.title = "a control";
    c.hazards = {haz};
    c.status = status;
    c.issue = status == Status::Planned ? 26 : 0;
    c.at = {"risk-controls.yaml", 3};
    return c;
}

}  // namespace exo::safety::test
