#pragma once
// build/safety/soup.md: the SOUP table with the versions this build used, the minimum the
// .deb declares, where each one's Debian bug list is, and ldd of each executable matched
// against the table.
#include <string>
#include <vector>

#include "tools/safety/problem.h"
#include "tools/safety/soup_check.h"
#include "tools/safety/soup_facts.h"
#include "tools/safety/soup_table.h"

namespace exo::safety {

std::string soupMarkdown(const std::vector<SoupItem>& table, const SoupFacts& facts,
                         const SoupCheck& check, const Problems& problems);

}  // namespace exo::safety
