#pragma once
// The SOUP table against the build. "Chosen" is what the project names itself: a library
// an executable links directly (its ELF NEEDED entries, which are also what dpkg-shlibdeps
// turns into the .deb's Depends), or a package owning a header one of our own files
// includes. The libraries those pull in (Qt's ICU, HarfBuzz, ...) come with the chosen
// package's own Debian dependencies and are listed, not judged.
//
// A problem: a chosen package in no entry, a directly linked library that no Debian
// package owns, an entry none of whose packages this build uses.
#include <map>
#include <string>
#include <vector>

#include "tools/safety/problem.h"
#include "tools/safety/soup_facts.h"
#include "tools/safety/soup_table.h"

namespace exo::safety {

struct SoupCheck {
    std::map<std::string, const SoupItem*> item_of_package;
    std::map<std::string, std::vector<std::string>> used_packages;  // item name -> seen
    std::vector<std::string> notes;
};

SoupCheck checkSoup(const std::vector<SoupItem>& table, const SoupFacts& facts, Problems& problems);

}  // namespace exo::safety
