#pragma once
// The audit chain is unkeyed: whoever holds the file (or, on a clinic server, the server)
// can rewrite rows and recompute every hash after them, and audit::verify() then passes.
// What such a rewrite cannot change is a head written down elsewhere before it: each PDF
// report prints the head of its time (headLine()), and a station can keep the heads it
// saw. Checked against those witnessed heads, a rewritten chain disagrees and says where.
#include <cstdint>
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db::audit {

struct Head {
    std::int64_t row = 0;  // the last row's id (0: an empty trail)
    std::string hash;      // its hash, lower-case hex
};

// The chain's head now (table audit_head).
Head currentHead(Connection& c);

// How a report prints it, and how a witness file holds it: "audit head: row N, sha256 HASH".
std::string headLine(const Head& head);

struct WitnessedHead {
    Head head;
    int line = 0;  // in the witness file, 1-based
};

// Every line that names a row ("row N") and a 64-digit hex hash, whatever the text around
// them (a line copied from a PDF report, from a station's file, from `audit verify`).
// Throws ValidationError when no line does.
std::vector<WitnessedHead> parseWitnessedHeads(const std::string& text);

struct WitnessCheck {
    int checked = 0;
    std::vector<std::string> disagreements;  // one sentence each, naming the line and the row
    bool ok() const { return disagreements.empty(); }
};

// Each witnessed head must still be in the chain: its row there, with the same hash.
WitnessCheck checkWitnessedHeads(Connection& c, const std::vector<WitnessedHead>& witnessed);

}  // namespace exo::db::audit
