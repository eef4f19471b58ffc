#include "db/impedance_repository.h"

#include <cmath>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/statement.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

constexpr const char* kJointName[kJoints] = {"shoulder", "elbow"};

// The five figures in the order of their columns (value, low, high each).
std::array<StoredFigure*, 5> figures(StoredJointImpedance& j) {
    return {&j.stiffness, &j.damping, &j.rest_angle, &j.reflex_gain, &j.reflex_threshold};
}
std::array<const StoredFigure*, 5> figures(const StoredJointImpedance& j) {
    return {&j.stiffness, &j.damping, &j.rest_angle, &j.reflex_gain, &j.reflex_threshold};
}

void check(const StoredImpedance& imp) {
    for (int j = 0; j < kJoints; ++j) {
        const StoredJointImpedance& joint = imp.joints[static_cast<std::size_t>(j)];
        const int code = static_cast<int>(joint.reason.code);
        if (code < 0 || code > kLastNotFittedCode)
            throw ValidationError(
                fmt::format("session {}: the {} joint's reason code {} is unknown (0 to {})",
                            imp.session_id, kJointName[j], code, kLastNotFittedCode));
        if (!joint.fitted) {
            if (joint.why_not.empty() || joint.reason.code == NotFittedCode::None)
                throw ValidationError(fmt::format(
                    "session {}: the {} joint is marked not fitted without a reason (why_not "
                    "must say why, and its reason must have a code other than None)",
                    imp.session_id, kJointName[j]));
            continue;
        }
        if (joint.reason.code != NotFittedCode::None || !joint.why_not.empty())
            throw ValidationError(fmt::format(
                "session {}: the {} joint is marked fitted with a reason why it was not (a "
                "fitted joint has the code None and no why_not)",
                imp.session_id, kJointName[j]));
        bool finite = std::isfinite(joint.r2);
        for (const StoredFigure* f : figures(joint))
            finite = finite && std::isfinite(f->value) && std::isfinite(f->ci_low) &&
                     std::isfinite(f->ci_high);
        if (!finite)
            throw ValidationError(fmt::format(
                "session {}: the {} joint's fit has a non-finite figure; store it as not "
                "fitted with the reason instead",
                imp.session_id, kJointName[j]));
    }
}

constexpr const char* kSelectJoints =
    "SELECT joint, fitted, why_not, stiffness, stiffness_low, stiffness_high, damping, "
    "damping_low, damping_high, rest_angle, rest_angle_low, rest_angle_high, reflex_gain, "
    "reflex_gain_low, reflex_gain_high, reflex_threshold, reflex_threshold_low, "
    "reflex_threshold_high, r2, catch_angle, samples, single_speed_band, why_not_code, "
    "why_not_measured, why_not_needed, why_not_torque, rom_low, rom_low_end, rom_low_torque, "
    "rom_high, rom_high_end, rom_high_torque, rom_end_feel_torque FROM session_impedance_joint "
    "WHERE session_id = ? ORDER BY joint";

StretchEnd stretchEnd(std::int64_t v) {
    return v == 1 ? StretchEnd::EndFeel : v == 2 ? StretchEnd::DriveLimit : StretchEnd::Plan;
}

// Columns first..first+2: angle, why, torque.
StoredRangeEnd readEnd(const Statement& st, int first) {
    return {st.getDouble(first), stretchEnd(st.getOptionalInt(first + 1).value_or(0)),
            st.getOptionalDouble(first + 2).value_or(0.0)};
}

void readJoints(Connection& c, StoredImpedance& imp) {
    Statement st = c.prepare(kSelectJoints);
    st.bind(1, imp.session_id);
    while (st.step()) {
        const auto j = st.getInt(0);
        if (j < 0 || j >= kJoints) continue;  // the CHECK keeps it so
        StoredJointImpedance& joint = imp.joints[static_cast<std::size_t>(j)];
        joint.fitted = st.getInt(1) != 0;
        joint.why_not = st.getText(2);
        int column = 3;
        for (StoredFigure* f : figures(joint)) {
            f->value = st.getOptionalDouble(column).value_or(0.0);
            f->ci_low = st.getOptionalDouble(column + 1).value_or(0.0);
            f->ci_high = st.getOptionalDouble(column + 2).value_or(0.0);
            column += 3;
        }
        joint.r2 = st.getOptionalDouble(18).value_or(0.0);
        joint.catch_angle = st.getOptionalDouble(19);
        joint.samples = st.getInt(20);
        joint.single_speed_band = st.getInt(21) != 0;
        // A code this version does not know (a later program's): its stored words.
        const auto code = st.getInt(22);
        joint.reason.code = code >= 0 && code <= kLastNotFittedCode
                                ? static_cast<NotFittedCode>(code)
                                : NotFittedCode::TextOnly;
        if (!joint.fitted && joint.reason.code == NotFittedCode::None)
            joint.reason.code = NotFittedCode::TextOnly;
        joint.reason.joint = static_cast<int>(j);
        joint.reason.measured = st.getOptionalDouble(23).value_or(0.0);
        joint.reason.needed = st.getOptionalDouble(24).value_or(0.0);
        joint.reason.torque = st.getOptionalDouble(25).value_or(0.0);
        if (!st.isNull(26) && !st.isNull(29)) {
            joint.range = StoredRange{readEnd(st, 26), readEnd(st, 29),
                                      st.getOptionalDouble(32).value_or(0.0)};
        }
    }
}

}  // namespace

void ImpedanceRepository::save(const StoredImpedance& imp) {
    check(imp);
    Transaction tx(c_);
    if (c_.queryInt(fmt::format("SELECT count(*) FROM session WHERE id = {}", imp.session_id)) != 1)
        throw ValidationError(fmt::format(
            "no session with id {}: its impedance was not stored (see `exorehab-cli session "
            "list`)",
            imp.session_id));
    // Replacing the session's row removes its joints too (ON DELETE CASCADE).
    c_.prepare("DELETE FROM session_impedance WHERE session_id = ?").bind(1, imp.session_id).run();
    c_.prepare(
          "INSERT INTO session_impedance (session_id, from_assessment, estimator_version) "
          "VALUES (?, ?, ?)")
        .bind(1, imp.session_id)
        .bind(2, imp.from_assessment ? 1 : 0)
        .bind(3, imp.estimator_version)
        .run();
    Statement st = c_.prepare(
        "INSERT INTO session_impedance_joint (session_id, joint, fitted, why_not, stiffness, "
        "stiffness_low, stiffness_high, damping, damping_low, damping_high, rest_angle, "
        "rest_angle_low, rest_angle_high, reflex_gain, reflex_gain_low, reflex_gain_high, "
        "reflex_threshold, reflex_threshold_low, reflex_threshold_high, r2, catch_angle, "
        "samples, single_speed_band, why_not_code, why_not_measured, why_not_needed, "
        "why_not_torque, rom_low, rom_low_end, rom_low_torque, rom_high, rom_high_end, "
        "rom_high_torque, rom_end_feel_torque) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
        "?, "
        "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (int j = 0; j < kJoints; ++j) {
        const StoredJointImpedance& joint = imp.joints[static_cast<std::size_t>(j)];
        st.reset();
        st.bind(1, imp.session_id).bind(2, j).bind(3, joint.fitted ? 1 : 0).bind(4, joint.why_not);
        int column = 5;
        for (const StoredFigure* f : figures(joint)) {
            for (double v : {f->value, f->ci_low, f->ci_high}) {
                if (joint.fitted)
                    st.bind(column, v);
                else
                    st.bindNull(column);
                ++column;
            }
        }
        if (joint.fitted)
            st.bind(20, joint.r2);
        else
            st.bindNull(20);
        st.bind(21, joint.catch_angle).bind(22, joint.samples);
        st.bind(23, joint.single_speed_band ? 1 : 0);
        st.bind(24, static_cast<int>(joint.reason.code));
        if (hasFigures(joint.reason.code))
            st.bind(25, joint.reason.measured).bind(26, joint.reason.needed);
        else
            st.bindNull(25).bindNull(26);
        if (joint.reason.code == NotFittedCode::TooStiff) st.bind(27, joint.reason.torque);
        if (const auto& r = joint.range) {
            int at = 28;
            for (const StoredRangeEnd& e : {r->low, r->high}) {
                st.bind(at, e.angle).bind(at + 1, static_cast<int>(e.ended_by));
                st.bind(at + 2, e.torque);
                at += 3;
            }
            st.bind(34, r->end_feel_torque);
        }
        st.run();
    }
    tx.commit();
}

std::optional<StoredImpedance> ImpedanceRepository::find(std::int64_t session_id) const {
    Statement st = c_.prepare(
        "SELECT from_assessment, estimator_version, computed_at FROM session_impedance WHERE "
        "session_id = ?");
    st.bind(1, session_id);
    if (!st.step()) return std::nullopt;
    StoredImpedance imp;
    imp.session_id = session_id;
    imp.from_assessment = st.getInt(0) != 0;
    imp.estimator_version = static_cast<int>(st.getInt(1));
    imp.computed_at = st.getText(2);
    readJoints(c_, imp);
    return imp;
}

std::vector<ImpedanceHistoryEntry> ImpedanceRepository::listForSubject(
    std::int64_t subject_id) const {
    // Session ids grow with their start: the id orders equal timestamps too.
    Statement st = c_.prepare(
        "SELECT s.id, s.started_at, s.kind, s.status FROM session s JOIN session_impedance i ON "
        "i.session_id = s.id WHERE s.subject_id = ? ORDER BY s.started_at, s.id");
    st.bind(1, subject_id);
    std::vector<ImpedanceHistoryEntry> out;
    while (st.step()) {
        ImpedanceHistoryEntry e;
        e.session_id = st.getInt(0);
        e.started_at = st.getText(1);
        e.kind = parseSessionKind(st.getText(2));
        e.status = parseSessionStatus(st.getText(3));
        out.push_back(std::move(e));
    }
    for (ImpedanceHistoryEntry& e : out) e.impedance = *find(e.session_id);
    return out;
}

}  // namespace exo::db
