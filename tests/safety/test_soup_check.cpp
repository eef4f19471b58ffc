// The SOUP table against a build's facts: what is chosen must be listed, what is listed
// must be used; the list carries the versions and the .deb's minimum.
#include <gtest/gtest.h>

#include <algorithm>

#include "tools/safety/soup_check.h"
#include "tools/safety/soup_report.h"

namespace exo::safety {
namespace {

const char* kTable = R"(soup:
  - name: SQLite 3
    kind: library
    packages: [libsqlite3-0, libsqlite3-dev]
    purpose: the database
    trusted: tested
    relied_on: transactions
    anomalies: WAL on a network file system
  - name: Eigen 3
    kind: header-only
    packages: [libeigen3-dev]
    purpose: algebra
    trusted: standard
    relied_on: fixed sizes
    anomalies: dynamic sizes allocate
)";

const char* kFacts =
    "# facts\n"
    "needed\texorehab-cli\tlibsqlite3.so.0\t/usr/lib/x86_64-linux-gnu/libsqlite3.so.0\t"
    "libsqlite3-0\n"
    "ldd\texorehab-cli\tlibsqlite3.so.0\t/usr/lib/x86_64-linux-gnu/libsqlite3.so.0\t"
    "libsqlite3-0\n"
    "ldd\texorehab-cli\tlibicuuc.so.72\t/usr/lib/x86_64-linux-gnu/libicuuc.so.72\tlibicu72\n"
    "include\tEigen/Core\t/usr/include/eigen3/Eigen/Core\tlibeigen3-dev\tcore/model/a.h\n"
    "include\tsqlite3.h\t/usr/include/sqlite3.h\tlibsqlite3-dev\tdb/connection.cpp\n"
    "package\tlibsqlite3-0\t3.40.1-2+deb12u2\tsqlite3\n"
    "package\tlibsqlite3-dev\t3.40.1-2+deb12u2\tsqlite3\n"
    "package\tlibeigen3-dev\t3.4.0-4\teigen3\n"
    "package\tlibicu72\t72.1-3\ticu\n"
    "depends\tlibsqlite3-0\t(>= 3.38.0)\n";

bool mentions(const Problems& problems, const std::string& what) {
    return std::any_of(problems.begin(), problems.end(),
                       [&](const Problem& p) { return p.text().find(what) != std::string::npos; });
}

std::string allOf(const Problems& problems) {
    std::string text;
    for (const auto& p : problems) text += p.text() + "\n";
    return text;
}

struct Soup {
    Problems problems;
    std::vector<SoupItem> table;
    SoupFacts facts;
    SoupCheck check;
    std::string markdown;
    explicit Soup(const std::string& facts_text, const std::string& table_text = kTable) {
        table = loadSoupTable(table_text, "soup.yaml", problems);
        facts = parseSoupFacts(facts_text, problems);
        check = checkSoup(table, facts, problems);
        markdown = soupMarkdown(table, facts, check, problems);
    }
};

TEST(SoupCheck, ACompleteTableHasNoProblemAndTheListHasTheVersions) {
    Soup soup(kFacts);
    EXPECT_TRUE(soup.problems.empty()) << allOf(soup.problems);
    const std::string& md = soup.markdown;
    EXPECT_NE(md.find("| SQLite 3 | library | libsqlite3-0 3.40.1-2+deb12u2<br>libsqlite3-dev "
                      "3.40.1-2+deb12u2 | libsqlite3-0 (>= 3.38.0) |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("https://bugs.debian.org/cgi-bin/pkgreport.cgi?src=sqlite3"),
              std::string::npos);
    EXPECT_NE(md.find("| Eigen 3 | header-only | libeigen3-dev 3.4.0-4 | - (compiled in) |"),
              std::string::npos);
    // ldd: the direct library is chosen, ICU is pulled in and not judged.
    EXPECT_NE(md.find("| libsqlite3.so.0 | libsqlite3-0 | chosen: SQLite 3 |"), std::string::npos);
    EXPECT_NE(md.find("| libicuuc.so.72 | libicu72 | pulled in by a chosen library |"),
              std::string::npos);
}

TEST(SoupCheck, ALinkedLibraryNotInTheTableFails) {
    Soup soup(std::string(kFacts) +
              "needed\texorehab\tlibzstd.so.1\t/lib/x86_64-linux-gnu/libzstd.so.1\tlibzstd1\n");
    EXPECT_TRUE(mentions(soup.problems,
                         "package libzstd1 (exorehab links libzstd.so.1) is in no "
                         "entry"))
        << allOf(soup.problems);
    EXPECT_NE(soup.markdown.find("**Check: FAILED**"), std::string::npos);
}

TEST(SoupCheck, AnIncludedHeadersPackageNotInTheTableFails) {
    Soup soup(std::string(kFacts) +
              "include\tCLI/CLI.hpp\t/usr/include/CLI/CLI.hpp\tlibcli11-dev\tapp/cli/main.cpp\n");
    EXPECT_TRUE(mentions(soup.problems,
                         "package libcli11-dev (app/cli/main.cpp includes "
                         "<CLI/CLI.hpp>) is in no entry"))
        << allOf(soup.problems);
}

TEST(SoupCheck, ALibraryNoPackageOwnsFails) {
    Soup soup(std::string(kFacts) +
              "needed\texorehab\tlibhome.so.1\t/usr/local/lib/libhome.so.1\t?\n");
    EXPECT_TRUE(mentions(soup.problems,
                         "links libhome.so.1 (/usr/local/lib/libhome.so.1), which "
                         "no Debian package owns"))
        << allOf(soup.problems);
}

TEST(SoupCheck, AnEntryTheBuildDoesNotUseFails) {
    std::string facts = kFacts;
    facts.erase(facts.find("include\tEigen"),
                facts.find("include\tsqlite3.h") - facts.find("include\tEigen"));
    Soup soup(facts);
    EXPECT_TRUE(mentions(soup.problems, "Eigen 3: this build uses none of its packages"))
        << allOf(soup.problems);
}

TEST(SoupCheck, AHeaderNotCompiledHereIsANoteNotAFailure) {
    Soup soup(std::string(kFacts) + "include\tgpiod.h\t?\t?\thal/unused.cpp\n");
    EXPECT_TRUE(soup.problems.empty()) << allOf(soup.problems);
    ASSERT_EQ(soup.check.notes.size(), 1u);
    EXPECT_NE(soup.check.notes[0].find("<gpiod.h>"), std::string::npos);
}

TEST(SoupCheck, TheTableIsReadStrictly) {
    std::string table = kTable;
    table.replace(table.find("kind: header-only"), 17, "kind: headers");
    table.replace(table.find("trusted: tested"), 15, "trust: tested");
    Soup soup(kFacts, table);
    EXPECT_TRUE(mentions(soup.problems, "kind is library, header-only, platform or test-tool"));
    EXPECT_TRUE(mentions(soup.problems, "unknown key 'trust'"));
    EXPECT_TRUE(mentions(soup.problems, "missing 'trusted'"));
}

}  // namespace
}  // namespace exo::safety
