#include "db/assessment_segments.h"

#include <string>

#include "db/statement.h"

namespace exo::db {
namespace {

AssessmentBand bandOf(const std::string& text) {
    for (auto b : {AssessmentBand::Slow, AssessmentBand::Fast, AssessmentBand::Hold}) {
        if (text == toString(b)) return b;
    }
    return AssessmentBand::Transit;
}

StretchEnd endOf(std::int64_t v) {
    return v == 1 ? StretchEnd::EndFeel : v == 2 ? StretchEnd::DriveLimit : StretchEnd::Plan;
}

}  // namespace

void saveAssessmentSegments(Connection& c, std::int64_t session_id,
                            const std::vector<AssessmentSegment>& segments) {
    c.prepare("DELETE FROM assessment_segment WHERE session_id = ?").bind(1, session_id).run();
    Statement st = c.prepare(
        "INSERT INTO assessment_segment (session_id, seq, joint, band, start_s, end_s, velocity, "
        "ended_by) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const AssessmentSegment& s = segments[i];
        st.reset();
        st.bind(1, session_id).bind(2, static_cast<std::int64_t>(i)).bind(3, s.joint);
        st.bind(4, toString(s.band)).bind(5, s.start).bind(6, s.end).bind(7, s.velocity);
        st.bind(8, static_cast<int>(s.ended_by)).run();
    }
}

std::vector<AssessmentSegment> loadAssessmentSegments(Connection& c, std::int64_t session_id) {
    Statement st = c.prepare(
        "SELECT joint, band, start_s, end_s, velocity, ended_by FROM assessment_segment WHERE "
        "session_id = ? ORDER BY seq");
    st.bind(1, session_id);
    std::vector<AssessmentSegment> out;
    while (st.step()) {
        AssessmentSegment s;
        s.joint = static_cast<int>(st.getInt(0));
        s.band = bandOf(st.getText(1));
        s.start = st.getDouble(2);
        s.end = st.getDouble(3);
        s.velocity = st.getDouble(4);
        s.ended_by = endOf(st.getInt(5));
        out.push_back(s);
    }
    return out;
}

}  // namespace exo::db
