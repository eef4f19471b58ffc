#pragma once
// The hand-written half of the SOUP list (docs/safety/soup.yaml): each library the project
// chose, with its Debian packages, its purpose, why it is trusted, what we rely on it for
// and the anomalies that matter. The versions come from the build (soup_facts.h).
#include <string>
#include <vector>

#include "tools/safety/problem.h"
#include "tools/safety/safety_records.h"

namespace exo::safety {

struct SoupItem {
    std::string name;
    std::string kind;                   // library, header-only, platform, test-tool
    std::vector<std::string> packages;  // every Debian package of it the build may use
    std::string purpose;
    std::string trusted;
    std::string relied_on;  // IEC 62304 5.3.3: the functions and performance we need of it
    std::string anomalies;  // the known anomalies that matter here, and what answers them
    SourceRef at;
};

std::vector<SoupItem> loadSoupTable(const std::string& text, const std::string& shown,
                                    Problems& problems);

}  // namespace exo::safety
