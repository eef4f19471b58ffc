#include "db/weights_repository.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/control/learned_state_blob.h"
#include "db/db_error.h"
#include "db/statement.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

WeightsRecord readWeights(const Statement& st) {
    WeightsRecord r;
    r.id = st.getInt(0);
    r.subject_id = st.getInt(1);
    r.controller_kind = st.getText(2);
    r.version = static_cast<int>(st.getInt(3));
    r.session_id = st.getOptionalInt(4);
    r.blob = st.getBlob(5);
    r.created_at = st.getText(6);
    if (const auto status = st.getOptionalText(7)) r.session_status = parseSessionStatus(*status);
    return r;
}

constexpr const char* kSelect =
    "SELECT w.id, w.subject_id, w.controller_kind, w.version, w.session_id, w.blob, "
    "w.created_at, s.status FROM learned_weights w LEFT JOIN session s ON s.id = w.session_id ";

}  // namespace

std::string weightsMismatch(const std::vector<std::uint8_t>& blob, const Controller& controller) {
    LearnedState stored;
    try {
        stored = decodeLearnedState(blob);
    } catch (const LearnedStateError& e) {
        return e.what();
    }
    const LearnedState wanted = decodeLearnedState(controller.saveLearnedState());
    if (stored.kind != wanted.kind) {
        return fmt::format("it is for controller '{}', not '{}'", stored.kind, wanted.kind);
    }
    if (stored.joints != wanted.joints) {
        return fmt::format("it is for {} joints, the controller has {}", stored.joints,
                           wanted.joints);
    }
    if (stored.shape != wanted.shape || stored.values.size() != wanted.values.size()) {
        return fmt::format(
            "its shape [{}] ({} values) differs from the controller's [{}] ({} values)",
            fmt::join(stored.shape, ", "), stored.values.size(), fmt::join(wanted.shape, ", "),
            wanted.values.size());
    }
    return {};
}

std::string nonFiniteWeights(const std::vector<std::uint8_t>& blob) {
    LearnedState state;
    try {
        state = decodeLearnedState(blob);
    } catch (const LearnedStateError& e) {
        return e.what();
    }
    for (std::size_t i = 0; i < state.values.size(); ++i) {
        if (!std::isfinite(state.values[i])) {
            return fmt::format("value {} of {} is {}", i + 1, state.values.size(), state.values[i]);
        }
    }
    return {};
}

WeightsRecord WeightsRepository::save(std::int64_t subject_id, std::string_view controller_kind,
                                      const std::vector<std::uint8_t>& blob,
                                      std::optional<std::int64_t> session_id) {
    try {
        const LearnedState state = decodeLearnedState(blob);
        if (state.kind != controller_kind) {
            throw DbError(fmt::format("the blob is for controller '{}', not '{}'", state.kind,
                                      controller_kind));
        }
    } catch (const LearnedStateError& e) {
        throw DbError(fmt::format("refusing to store learned weights: {}", e.what()));
    }
    // A NaN or an infinity would make the next session that starts from it fail.
    if (const std::string bad = nonFiniteWeights(blob); !bad.empty()) {
        throw DbError(fmt::format(
            "refusing to store learned weights: {}; only finite values can be reused", bad));
    }
    Transaction tx(c_);
    Statement next = c_.prepare(
        "SELECT coalesce(max(version), 0) + 1 FROM learned_weights "
        "WHERE subject_id = ? AND controller_kind = ?");
    next.bind(1, subject_id).bind(2, controller_kind);
    next.step();
    const auto version = next.getInt(0);
    Statement st = c_.prepare(
        "INSERT INTO learned_weights (subject_id, controller_kind, version, session_id, blob) "
        "VALUES (?, ?, ?, ?, ?)");
    st.bind(1, subject_id).bind(2, controller_kind).bind(3, version).bind(4, session_id);
    st.bind(5, std::span<const std::uint8_t>(blob)).run();
    const auto id = c_.lastInsertId();
    tx.commit();
    Statement back = c_.prepare(std::string(kSelect) + "WHERE w.id = ?");
    back.bind(1, id);
    back.step();
    return readWeights(back);
}

std::vector<WeightsRecord> WeightsRepository::list(std::int64_t subject_id) const {
    Statement st = c_.prepare(std::string(kSelect) +
                              "WHERE w.subject_id = ? ORDER BY w.controller_kind, w.version");
    st.bind(1, subject_id);
    std::vector<WeightsRecord> out;
    while (st.step()) out.push_back(readWeights(st));
    return out;
}

WeightsLookup WeightsRepository::latestMatching(std::int64_t subject_id,
                                                const Controller& controller) const {
    Statement st =
        c_.prepare(std::string(kSelect) +
                   "WHERE w.subject_id = ? AND w.controller_kind = ? ORDER BY w.version DESC");
    st.bind(1, subject_id).bind(2, controller.kind());
    WeightsLookup lookup;
    while (st.step()) {
        WeightsRecord r = readWeights(st);
        const std::string why = weightsMismatch(r.blob, controller);
        if (!why.empty()) {
            lookup.refused.push_back(fmt::format("learned weights version {} (id {}) refused: {}",
                                                 r.version, r.id, why));
        } else if (!r.fromFinishedSession()) {
            lookup.unfinished.push_back(std::move(r));
        } else {
            lookup.match = std::move(r);
            break;
        }
    }
    return lookup;
}

std::optional<WeightsRecord> WeightsRepository::learnedIn(std::int64_t session_id) const {
    Statement st =
        c_.prepare(std::string(kSelect) + "WHERE w.session_id = ? ORDER BY w.version DESC LIMIT 1");
    st.bind(1, session_id);
    if (!st.step()) return std::nullopt;
    return readWeights(st);
}

}  // namespace exo::db
