#include "tools/safety/soup_check.h"

#include <set>

namespace exo::safety {

SoupCheck checkSoup(const std::vector<SoupItem>& table, const SoupFacts& facts,
                    Problems& problems) {
    SoupCheck check;
    for (const auto& item : table) {
        for (const auto& p : item.packages) check.item_of_package[p] = &item;
    }
    std::set<std::string> seen;
    std::set<std::string> said;  // one problem per missing package
    const auto chosen = [&](const std::string& package, const std::string& why) {
        if (package == "?") return;
        seen.insert(package);
        if (check.item_of_package.count(package) == 0 && said.insert(package).second) {
            problems.push_back({"docs/safety/soup.yaml", "package " + package + " (" + why +
                                                             ") is in no entry of the table"});
        }
    };
    for (const auto& lib : facts.needed) {
        if (lib.package == "?") {
            problems.push_back({lib.executable, "links " + lib.soname + " (" + lib.path +
                                                    "), which no Debian package owns"});
            continue;
        }
        chosen(lib.package, lib.executable + " links " + lib.soname);
    }
    for (const auto& h : facts.includes) {
        if (h.path == "?") {
            check.notes.push_back("<" + h.header + "> (" + h.includer +
                                  ") is in no dependency file of this build: not compiled here");
            continue;
        }
        if (h.package == "?") {
            problems.push_back({h.includer, "includes <" + h.header + "> (" + h.path +
                                                "), which no Debian package owns"});
            continue;
        }
        chosen(h.package, h.includer + " includes <" + h.header + ">");
    }
    for (const auto& item : table) {
        auto& used = check.used_packages[item.name];
        for (const auto& p : item.packages) {
            if (seen.count(p) != 0) used.push_back(p);
        }
        if (used.empty()) {
            problems.push_back({item.at.text(), item.name + ": this build uses none of its "
                                                            "packages (remove the entry?)"});
        }
        for (const auto& p : item.packages) {
            if (facts.packages.count(p) == 0 && seen.count(p) == 0) {
                check.notes.push_back(item.name + ": package " + p +
                                      " is used neither by the executables nor by our includes");
            }
        }
    }
    return check;
}

}  // namespace exo::safety
