#include "db/change_notice.h"

#include <nlohmann/json.hpp>

namespace exo::db {

std::optional<ChangeNotice> parseChangeNotice(std::string_view payload) {
    const nlohmann::json j = nlohmann::json::parse(payload, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) return std::nullopt;
    const auto table = j.find("table");
    const auto op = j.find("op");
    const auto id = j.find("id");
    if (table == j.end() || !table->is_string() || op == j.end() || !op->is_string() ||
        id == j.end() || !id->is_number_integer()) {
        return std::nullopt;
    }
    ChangeNotice notice;
    notice.table = table->get<std::string>();
    const std::string op_text = op->get<std::string>();
    if (op_text == "insert") {
        notice.op = ChangeNotice::Op::Insert;
    } else if (op_text == "update") {
        notice.op = ChangeNotice::Op::Update;
    } else if (op_text == "delete") {
        notice.op = ChangeNotice::Op::Delete;
    } else {
        return std::nullopt;
    }
    notice.id = id->get<std::int64_t>();
    // null when the subject is unknown (a fit whose session went in the same transaction).
    if (const auto subject = j.find("subject_id");
        subject != j.end() && subject->is_number_integer()) {
        notice.subject_id = subject->get<std::int64_t>();
    }
    return notice;
}

}  // namespace exo::db
