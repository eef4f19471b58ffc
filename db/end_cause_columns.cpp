#include "db/end_cause_columns.h"

#include <cstdint>

namespace exo::db {

void bindEndCause(Statement& st, int first, const std::optional<EndCause>& cause) {
    if (!cause) return;
    st.bind(first, static_cast<std::int64_t>(cause->code))
        .bind(first + 1, static_cast<std::int64_t>(cause->event_code))
        .bind(first + 2, cause->t);
    if (cause->joint) st.bind(first + 3, static_cast<std::int64_t>(*cause->joint));
    st.bind(first + 4, cause->value1).bind(first + 5, cause->value2);
}

std::optional<EndCause> readEndCause(const Statement& st, int first) {
    const auto code = st.getOptionalInt(first);
    if (!code) return std::nullopt;
    EndCause c;
    c.code = static_cast<EndCode>(*code);
    c.event_code = static_cast<int>(st.getOptionalInt(first + 1).value_or(0));
    c.t = st.getOptionalDouble(first + 2).value_or(0.0);
    if (const auto joint = st.getOptionalInt(first + 3)) c.joint = static_cast<int>(*joint);
    c.value1 = st.getOptionalDouble(first + 4).value_or(0.0);
    c.value2 = st.getOptionalDouble(first + 5).value_or(0.0);
    return c;
}

}  // namespace exo::db
