#include "db/audit_witness.h"

#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/statement.h"

namespace exo::db::audit {

Head currentHead(Connection& c) {
    Statement st = c.prepare("SELECT last_id, hash FROM audit_head WHERE id = 1");
    if (!st.step()) throw DbError("the audit trail has no head row (audit_head)");
    return Head{st.getInt(0), st.getText(1)};
}

std::string headLine(const Head& head) {
    return fmt::format("audit head: row {}, sha256 {}", head.row, head.hash);
}

std::vector<WitnessedHead> parseWitnessedHeads(const std::string& text) {
    static const std::regex row_re(R"(\brow\s+(\d+)\b)", std::regex::icase);
    static const std::regex hash_re(R"(\b([0-9a-fA-F]{64})\b)");
    std::vector<WitnessedHead> out;
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        std::smatch row, hash;
        if (!std::regex_search(line, row, row_re) || !std::regex_search(line, hash, hash_re))
            continue;
        WitnessedHead w;
        w.head.row = std::stoll(row[1].str());
        w.head.hash = hash[1].str();
        for (char& ch : w.head.hash) ch = static_cast<char>(std::tolower(ch));
        w.line = n;
        out.push_back(std::move(w));
    }
    if (out.empty()) {
        throw ValidationError(
            "no audit head in the witness file: give lines such as \"audit head: row 42, "
            "sha256 <64 hex digits>\" (as every PDF report prints it)");
    }
    return out;
}

WitnessCheck checkWitnessedHeads(Connection& c, const std::vector<WitnessedHead>& witnessed) {
    WitnessCheck check;
    Statement st = c.prepare("SELECT hash FROM audit WHERE id = ?1");
    for (const WitnessedHead& w : witnessed) {
        ++check.checked;
        if (w.head.row == 0) continue;  // an empty trail's head: nothing to compare
        st.reset();
        st.bind(1, w.head.row);
        if (!st.step()) {
            check.disagreements.push_back(fmt::format(
                "line {}: row {} was witnessed but is not in the chain: rows were removed", w.line,
                w.head.row));
            continue;
        }
        const std::string hash = st.getText(0);
        if (hash != w.head.hash) {
            check.disagreements.push_back(fmt::format(
                "line {}: row {} has hash {} in the chain but was witnessed with {}: the chain "
                "was rewritten after it was witnessed",
                w.line, w.head.row, hash.substr(0, 16), w.head.hash.substr(0, 16)));
        }
    }
    return check;
}

}  // namespace exo::db::audit
