#include "tools/safety/test_tags.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace exo::safety {
namespace {

const std::regex kCppTag(R"(^\s*//\s*verifies:(.*)$)");
const std::regex kShellTag(R"(^\s*#\s*verifies:(.*)$)");
const std::regex kCppComment(R"(^\s*//)");
const std::regex kShellComment(R"(^\s*#)");
const std::regex kGTest(
    R"(^\s*(?:TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\(\s*(\w+)\s*,\s*(\w+)\s*\))");
const std::regex kQtOutOfClass(R"(^\s*void\s+(\w+)::(\w+)\(\s*\))");
const std::regex kQtInClass(R"(^\s*void\s+(\w+)\(\s*\))");
const std::regex kClass(R"(^\s*class\s+(\w+))");
const std::regex kShellCase(R"(^\s*([A-Za-z0-9_.|\t -]+?)\))");
const std::regex kId(R"([A-Z]+-[0-9]+)");

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The ids of a tag's text: each token must be one.
std::vector<std::string> tagIds(const std::string& text, const std::string& where,
                                Problems& problems) {
    std::string spaced = text;
    std::replace(spaced.begin(), spaced.end(), ',', ' ');
    std::istringstream in(spaced);
    std::vector<std::string> ids;
    for (std::string token; in >> token;) {
        if (std::regex_match(token, kId)) {
            ids.push_back(token);
        } else {
            problems.push_back({where, "'" + token + "' in a tag is not an id (RC-n, REQ-n)"});
        }
    }
    if (ids.empty() && problems.empty()) problems.push_back({where, "a tag without an id"});
    return ids;
}

// The class whose body holds line `index`: the nearest `class X` above it.
std::string enclosingClass(const std::vector<std::string>& lines, std::size_t index) {
    std::smatch m;
    for (std::size_t i = index; i-- > 0;) {
        if (std::regex_search(lines[i], m, kClass)) return m[1];
    }
    return {};
}

}  // namespace

std::string TaggedTest::label() const {
    switch (kind) {
        case TestKind::GTest:
            return name;
        case TestKind::QtTest:
            return name + "()";
        case TestKind::ShellCase:
            return path.filename().string() + " " + name;
    }
    return name;
}

void scanTags(const std::string& text, const std::filesystem::path& path, const std::string& shown,
              std::vector<TaggedTest>& tests, Problems& problems) {
    const bool shell = path.extension() == ".sh";
    const std::regex& tag = shell ? kShellTag : kCppTag;
    const std::regex& comment = shell ? kShellComment : kCppComment;
    const auto lines = splitLines(text);
    std::vector<std::string> pending;  // ids of the tags read since the last test
    int tag_line = 0;
    std::smatch m;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string where = shown + ":" + std::to_string(i + 1);
        if (std::regex_match(lines[i], m, tag)) {
            Problems found;
            for (auto& id : tagIds(m[1], where, found)) pending.push_back(id);
            problems.insert(problems.end(), found.begin(), found.end());
            if (tag_line == 0) tag_line = static_cast<int>(i + 1);
            continue;
        }
        if (pending.empty() && tag_line == 0) continue;
        if (std::regex_search(lines[i], comment)) continue;  // a comment between tag and test

        TaggedTest t;
        t.file = shown;
        t.path = path;
        t.line = static_cast<int>(i + 1);
        t.ids = pending;
        std::vector<std::string> names;
        if (shell) {
            if (std::regex_search(lines[i], m, kShellCase)) {
                t.kind = TestKind::ShellCase;
                std::istringstream alternatives(m[1].str());
                for (std::string n; std::getline(alternatives, n, '|');) {
                    const auto first = n.find_first_not_of(" \t");
                    if (first != std::string::npos) {
                        names.push_back(n.substr(first, n.find_last_not_of(" \t") - first + 1));
                    }
                }
            }
        } else if (std::regex_search(lines[i], m, kGTest)) {
            t.kind = TestKind::GTest;
            names.push_back(m[1].str() + "." + m[2].str());
        } else if (std::regex_search(lines[i], m, kQtOutOfClass)) {
            t.kind = TestKind::QtTest;
            names.push_back(m[1].str() + "::" + m[2].str());
        } else if (std::regex_search(lines[i], m, kQtInClass)) {
            const std::string owner = enclosingClass(lines, i);
            t.kind = TestKind::QtTest;
            if (!owner.empty()) names.push_back(owner + "::" + m[1].str());
        }
        if (names.empty()) {
            problems.push_back({shown + ":" + std::to_string(tag_line),
                                "the tag is not right above a test (TEST, a Qt test function "
                                "or a script's case)"});
        }
        for (const auto& n : names) {
            t.name = n;
            tests.push_back(t);
        }
        pending.clear();
        tag_line = 0;
    }
    if (tag_line != 0) {
        problems.push_back({shown + ":" + std::to_string(tag_line), "the tag is above no test"});
    }
}

std::vector<TaggedTest> scanTagsUnder(const std::filesystem::path& root,
                                      const std::filesystem::path& dir, Problems& problems) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        const auto ext = entry.path().extension();
        if (entry.is_regular_file() && (ext == ".cpp" || ext == ".h" || ext == ".sh")) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    std::vector<TaggedTest> tests;
    for (const auto& file : files) {
        std::ifstream in(file);
        std::ostringstream text;
        text << in.rdbuf();
        const std::string shown = std::filesystem::relative(file, root).string();
        scanTags(text.str(), std::filesystem::absolute(file).lexically_normal(), shown, tests,
                 problems);
    }
    return tests;
}

}  // namespace exo::safety
