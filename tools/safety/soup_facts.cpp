#include "tools/safety/soup_facts.h"

#include <sstream>

namespace exo::safety {

SoupFacts parseSoupFacts(const std::string& text, Problems& problems) {
    SoupFacts facts;
    std::istringstream in(text);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, '\t');) f.push_back(field);
        const std::string where = "soup facts:" + std::to_string(number);
        const auto need = [&](std::size_t n) {
            if (f.size() == n) return true;
            problems.push_back(
                {where, "'" + f[0] + "' takes " + std::to_string(n - 1) + " fields: " + line});
            return false;
        };
        if ((f[0] == "needed" || f[0] == "ldd") && need(5)) {
            (f[0] == "needed" ? facts.needed : facts.ldd).push_back({f[1], f[2], f[3], f[4]});
        } else if (f[0] == "include" && need(5)) {
            facts.includes.push_back({f[1], f[2], f[3], f[4]});
        } else if (f[0] == "package" && need(4)) {
            facts.packages[f[1]] = {f[2], f[3]};
        } else if (f[0] == "depends" && need(3)) {
            facts.depends[f[1]] = f[2];
        } else if (f[0] != "needed" && f[0] != "ldd" && f[0] != "include" && f[0] != "package" &&
                   f[0] != "depends") {
            problems.push_back({where, "unknown fact '" + f[0] + "'"});
        }
    }
    return facts;
}

}  // namespace exo::safety
