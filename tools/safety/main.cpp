// exorehab-safety: the risk file's checks, run by scripts/check-traceability.sh and
// scripts/check-soup.sh (which gather the build's facts and name the files).
//   exorehab-safety trace --root R --ctest-json F --compile-commands F --junit F
//                         --last-test-log F --out build/safety/traceability.md [--revision R]
//   exorehab-safety soup --table docs/safety/soup.yaml --facts F --out build/safety/soup.md
// Exit status: 0 the check passed, 1 it found problems (listed on stderr), 2 bad use.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tools/safety/ctest_inventory.h"
#include "tools/safety/ctest_results.h"
#include "tools/safety/safety_file_check.h"
#include "tools/safety/safety_file_loader.h"
#include "tools/safety/soup_check.h"
#include "tools/safety/soup_report.h"
#include "tools/safety/test_tags.h"
#include "tools/safety/trace_check.h"
#include "tools/safety/trace_matrix.h"

namespace fs = std::filesystem;
using namespace exo::safety;

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFile(const std::string& path, const std::string& text) {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot be written");
}

int report(const char* check, const Problems& problems, const std::string& out) {
    for (const auto& p : problems) std::cerr << check << ": " << p.text() << "\n";
    std::cout << check << ": " << (problems.empty() ? "passed" : "FAILED") << ", "
              << problems.size() << " problem" << (problems.size() == 1 ? "" : "s") << "; " << out
              << "\n";
    return problems.empty() ? 0 : 1;
}

struct TraceOptions {
    std::string root = ".", ctest_json, compile_commands, junit, last_test_log, out, revision;
};

int runTrace(const TraceOptions& o) {
    Problems problems;
    const fs::path root = fs::absolute(o.root);
    const SafetyFile file = loadSafetyFile(root / "docs/safety", "docs/safety", problems);
    checkSafetyFile(file, root, problems);
    const auto tags = scanTagsUnder(root, root / "tests", problems);
    const Inventory inventory =
        parseInventory(readFile(o.ctest_json), readFile(o.compile_commands), problems);
    const CtestRun run = parseRun(readFile(o.junit), readFile(o.last_test_log), problems);
    const Trace trace = traceTests(file, tags, inventory, run, problems);
    for (const auto& note : trace.notes) std::cout << "check-traceability: note: " << note << "\n";
    writeFile(o.out, traceabilityMarkdown(file, trace, problems, {run.started, o.revision}));
    int controls = 0, verified = 0;
    for (const auto& c : file.controls) {
        if (c.status != Status::Implemented) continue;
        ++controls;
        const auto found = trace.coverage.find(c.id);
        verified += found != trace.coverage.end() && found->second.verdict == "verified";
    }
    std::cout << "check-traceability: " << file.hazards.size() << " hazards, "
              << file.controls.size() << " risk controls (" << controls << " implemented, "
              << verified << " of them verified by a test that passed here), "
              << file.requirements.size() << " requirements, " << tags.size() << " tagged tests\n";
    return report("check-traceability", problems, o.out);
}

int runSoup(const std::string& table_path, const std::string& facts_path, const std::string& out) {
    Problems problems;
    const auto table = loadSoupTable(readFile(table_path), table_path, problems);
    const SoupFacts facts = parseSoupFacts(readFile(facts_path), problems);
    const SoupCheck check = checkSoup(table, facts, problems);
    writeFile(out, soupMarkdown(table, facts, check, problems));
    std::cout << "check-soup: " << table.size() << " entries; " << facts.needed.size()
              << " libraries linked directly, " << facts.ldd.size() << " in ldd, "
              << facts.includes.size() << " headers included\n";
    return report("check-soup", problems, out);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"The risk file's checks: traceability and the SOUP list"};
    app.require_subcommand(1);
    TraceOptions trace;
    auto* t = app.add_subcommand("trace", "the traceability matrix from the tags and the run");
    t->add_option("--root", trace.root, "the repository")->check(CLI::ExistingDirectory);
    t->add_option("--ctest-json", trace.ctest_json, "ctest --show-only=json-v1")->required();
    t->add_option("--compile-commands", trace.compile_commands, "the build's")->required();
    t->add_option("--junit", trace.junit, "ctest --output-junit of the run")->required();
    t->add_option("--last-test-log", trace.last_test_log, "its LastTest.log")->required();
    t->add_option("--out", trace.out, "the matrix (Markdown)")->required();
    t->add_option("--revision", trace.revision, "the commit checked");
    std::string table, facts, soup_out;
    auto* s = app.add_subcommand("soup", "the SOUP list from the build's facts");
    s->add_option("--table", table, "docs/safety/soup.yaml")->required();
    s->add_option("--facts", facts, "from scripts/check-soup.sh")->required();
    s->add_option("--out", soup_out, "the list (Markdown)")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        return t->parsed() ? runTrace(trace) : runSoup(table, facts, soup_out);
    } catch (const std::exception& e) {
        std::cerr << "exorehab-safety: " << e.what() << "\n";
        return 2;
    }
}
