#include "services/records/change_set.h"

#include <set>
#include <string>

#include "core/math/types.h"

namespace exo::records {

nlohmann::json subjectFields(const db::Subject& s) {
    nlohmann::json j{{"code", s.code},
                     {"sex", std::string(1, s.sex)},
                     {"birth_year", s.birth_year},
                     {"body_mass_kg", s.body_mass_kg},
                     {"height_m", s.height_m},
                     {"notes", s.notes},
                     {"archived", s.archived}};
    j["dominant_side"] = s.dominant_side ? nlohmann::json(*s.dominant_side) : nlohmann::json();
    for (int k = 0; k < kJoints; ++k) {
        j[std::string("rom_") + kJointNames[k]] =
            s.rom[k] ? nlohmann::json::array({s.rom[k]->min, s.rom[k]->max}) : nlohmann::json();
    }
    return j;
}

nlohmann::json exerciseFields(const db::ExerciseRecord& r) {
    nlohmann::json j{{"name", r.exercise.name},
                     {"duration_s", r.exercise.duration},
                     {"ramp_in_s", r.ramp_in_s},
                     {"notes", r.notes}};
    for (int k = 0; k < kJoints; ++k) {
        const JointSinusoid& m = r.exercise.joints[k];
        j[std::string("motion_") + kJointNames[k]] = {
            {"a_rad", m.A}, {"b_rad", m.B}, {"omega_rad_s", m.omega}, {"phi_rad", m.phi}};
    }
    return j;
}

nlohmann::json changeSet(const nlohmann::json& before, const nlohmann::json& after) {
    std::set<std::string> keys;
    for (const auto* side : {&before, &after}) {
        if (!side->is_object()) continue;
        for (const auto& [key, value] : side->items()) keys.insert(key);
    }
    nlohmann::json out = nlohmann::json::object();
    for (const std::string& key : keys) {
        const nlohmann::json old_value =
            before.is_object() ? before.value(key, nlohmann::json()) : nlohmann::json();
        const nlohmann::json new_value =
            after.is_object() ? after.value(key, nlohmann::json()) : nlohmann::json();
        if (old_value != new_value) out[key] = {{"old", old_value}, {"new", new_value}};
    }
    return out;
}

}  // namespace exo::records
