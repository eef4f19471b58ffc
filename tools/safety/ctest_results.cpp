#include "tools/safety/ctest_results.h"

#include <regex>
#include <sstream>
#include <vector>

#include "tools/safety/ctest_inventory.h"

namespace exo::safety {
namespace {

std::string unescapeXml(std::string s) {
    static const std::pair<const char*, const char*> kEntities[] = {
        {"&quot;", "\""}, {"&apos;", "'"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}};
    for (const auto& [entity, plain] : kEntities) {
        for (std::size_t at = s.find(entity); at != std::string::npos;
             at = s.find(entity, at + 1)) {
            s.replace(at, std::string(entity).size(), plain);
        }
    }
    return s;
}

std::string attribute(const std::string& tag, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const auto start = tag.find(key);
    if (start == std::string::npos) return {};
    const auto from = start + key.size();
    return unescapeXml(tag.substr(from, tag.find('"', from) - from));
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// Folds one more reported line into a test's result.
void fold(Result& into, Outcome seen, const std::string& reason) {
    if (seen == Outcome::Failed || into.outcome == Outcome::Failed) {
        into.outcome = Outcome::Failed;
    } else if (seen == Outcome::Passed || into.outcome == Outcome::Passed) {
        into.outcome = Outcome::Passed;
    } else {
        into.outcome = Outcome::Skipped;
        if (into.reason.empty()) into.reason = reason;
    }
}

}  // namespace

const char* toString(Outcome outcome) {
    switch (outcome) {
        case Outcome::Passed:
            return "passed";
        case Outcome::Failed:
            return "FAILED";
        case Outcome::Skipped:
            return "not run here";
        case Outcome::NotRun:
            return "not in this run";
    }
    return "?";
}

CtestRun parseRun(const std::string& junit_xml, const std::string& last_test_log,
                  Problems& problems) {
    CtestRun run;
    // The JUnit file: <testcase name=".." status="run|fail|notrun|disabled"> ... </testcase>
    for (std::size_t at = junit_xml.find("<testcase "); at != std::string::npos;
         at = junit_xml.find("<testcase ", at + 1)) {
        const std::string tag = junit_xml.substr(at, junit_xml.find('>', at) - at);
        const std::string name = attribute(tag, "name");
        const std::string status = attribute(tag, "status");
        const auto end = junit_xml.find("</testcase>", at);
        const std::string body = junit_xml.substr(at, end - at);
        Result r;
        if (status == "run") {
            r.outcome = Outcome::Passed;
        } else if (status == "fail") {
            r.outcome = Outcome::Failed;
        } else if (status == "notrun" && body.find("<skipped") != std::string::npos) {
            r.outcome = Outcome::Skipped;
        }
        run.results[name] = r;
    }
    // LastTest.log: "N/M Test: NAME", later "Output:", a rule, the output, "<end of output>".
    static const std::regex kTestLine(R"(^[0-9]+/[0-9]+ Test: (.*)$)");
    const auto lines = splitLines(last_test_log);
    std::string current;
    bool in_output = false;
    std::string output;
    std::smatch m;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& line = lines[i];
        if (in_output) {
            const auto marker = line.rfind("<end of output>");
            if (marker != std::string::npos && marker + 15 == line.size()) {
                output += line.substr(0, marker);
                run.outputs[current] = output;
                in_output = false;
            } else {
                output += line + "\n";
            }
        } else if (line.rfind("Start testing: ", 0) == 0) {
            run.started = line.substr(15);
        } else if (std::regex_match(line, m, kTestLine)) {
            current = m[1];
        } else if (line == "Output:" && !current.empty()) {
            in_output = true;
            output.clear();
            ++i;  // the rule under "Output:"
        }
    }
    if (run.results.empty()) {
        problems.push_back({"the JUnit results", "no test in them: run the README's test command"});
    }
    if (run.outputs.empty() && !run.results.empty()) {
        problems.push_back({"LastTest.log",
                            "it holds no test, so it is not the run of the JUnit "
                            "results (was ctest run again since?): run the "
                            "README's test command again"});
        return run;
    }
    for (auto& [name, result] : run.results) {
        const auto out = run.outputs.find(name);
        if (out == run.outputs.end()) {
            problems.push_back({name,
                                "in the JUnit results but not in LastTest.log: the two "
                                "files are of different runs (run the README's test "
                                "command again)"});
            continue;
        }
        if (result.outcome == Outcome::Skipped) result.reason = skipReason(out->second);
    }
    for (const auto& [name, text] : run.outputs) {
        if (run.results.count(name) == 0) {
            problems.push_back({name,
                                "in LastTest.log but not in the JUnit results: the two "
                                "files are of different runs"});
        }
    }
    return run;
}

Result gtestResultIn(const std::string& output, const std::string& suite_dot_name) {
    static const std::regex kLine(R"(\[\s*(OK|FAILED|SKIPPED)\s*\] (\S+))");
    Result result;
    for (const auto& line : splitLines(output)) {
        std::smatch m;
        if (!std::regex_search(line, m, kLine) || !isGTestInstance(m[2], suite_dot_name)) continue;
        const Outcome o = m[1] == "OK"       ? Outcome::Passed
                          : m[1] == "FAILED" ? Outcome::Failed
                                             : Outcome::Skipped;
        fold(result, o, "skipped in the guest");
    }
    return result;
}

Result qtResultIn(const std::string& output, const std::string& class_and_function) {
    // Qt names the class with its namespaces: "PASS   : exo::ui::test::PageTests::stop()".
    static const std::regex kLine(
        R"(^(PASS|FAIL!|SKIP|XFAIL|XPASS|BPASS|BFAIL)\s*: ((?:\w+::)*\w+::\w+)\()");
    const std::string qualified = "::" + class_and_function;
    Result result;
    for (const auto& line : splitLines(output)) {
        std::smatch m;
        if (!std::regex_search(line, m, kLine)) continue;
        const std::string name = m[2];
        if (name != class_and_function &&
            (name.size() < qualified.size() ||
             name.compare(name.size() - qualified.size(), qualified.size(), qualified) != 0)) {
            continue;
        }
        const std::string verdict = m[1];
        const Outcome o = (verdict == "PASS" || verdict == "XFAIL" || verdict == "BPASS")
                              ? Outcome::Passed
                          : verdict == "SKIP" ? Outcome::Skipped
                                              : Outcome::Failed;
        const auto close = line.find(')');
        fold(result, o, close == std::string::npos ? line : trim(line.substr(close + 1)));
    }
    return result;
}

std::string skipReason(const std::string& output) {
    const auto lines = splitLines(output);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string line = trim(lines[i]);
        if (line.size() >= 7 && line.compare(line.size() - 7, 7, "Skipped") == 0 &&
            i + 1 < lines.size() && !trim(lines[i + 1]).empty()) {
            return trim(lines[i + 1]);  // GoogleTest: "file:line: Skipped", then the message
        }
        if (line.rfind("SKIPPED: ", 0) == 0) return line.substr(9);
        if (line.rfind("SKIP ", 0) == 0 || line.rfind("SKIP: ", 0) == 0) return line;
    }
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
        if (!trim(*it).empty()) return trim(*it);
    }
    return "no reason given";
}

}  // namespace exo::safety
