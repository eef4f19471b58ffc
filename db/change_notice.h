#pragma once
// One change a server announced (db/migration_change_notices.cpp sends them): the table,
// the operation and the ids, never the row's contents.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace exo::db {

struct ChangeNotice {
    enum class Op { Insert, Update, Delete };
    std::string table;  // "subject", "exercise", "session", "session_impedance", ...
    Op op = Op::Insert;
    std::int64_t id = 0;          // the row's id (session_impedance: its session's)
    std::int64_t subject_id = 0;  // the subject the row belongs to; 0: none or unknown
};

// The notice in a NOTIFY payload such as {"table":"session","op":"update","id":12,
// "subject_id":3}; nullopt for a payload that is not one (not JSON, no table, no id).
std::optional<ChangeNotice> parseChangeNotice(std::string_view payload);

}  // namespace exo::db
