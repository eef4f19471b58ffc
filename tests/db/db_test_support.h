#pragma once
// Helpers of the db tests: a fresh folder per test, deterministic telemetry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/model/plant_params.h"
#include "core/runtime/session_types.h"
#include "db/database.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"

namespace exo::db::test {

class TempDir {
  public:
    TempDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "exorehab-db-test-XXXXXX").string();
        path_ = ::mkdtemp(pattern.data());
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

inline std::vector<char> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::array<JointLimits, kJoints> deviceLimits() { return PlantParams{}.limits; }

// A sample whose every field depends on k (no two samples alike, no field constant).
inline TelemetrySample sampleAt(std::uint64_t k) {
    TelemetrySample s;
    const double t = static_cast<double>(k) * 1e-3;
    s.cycle = k;
    s.t = t;
    Vec2* vectors[] = {&s.q,     &s.dq,      &s.q_des,    &s.dq_des, &s.u,
                       &s.u_cmd, &s.u_model, &s.u_robust, &s.u_meas};
    int i = 0;
    for (Vec2* v : vectors) {
        *v = Vec2(std::sin(0.4 * t + i), std::cos(0.5 * t - i) * (i + 1));
        ++i;
    }
    s.s_norm = std::abs(std::sin(t)) + 1e-9 * static_cast<double>(k);
    s.w_norm = 1.0 / (1.0 + t);
    s.parameter_count = 8;
    for (int p = 0; p < 8; ++p) s.parameters[p] = std::sin(t * (p + 1)) / 3.0;
    s.state = k % 7 == 0 ? SessionState::Running : SessionState::Paused;
    s.flags = static_cast<std::uint32_t>(k % 5);
    return s;
}

inline void expectSameSample(const TelemetrySample& a, const TelemetrySample& b) {
    ASSERT_EQ(a.cycle, b.cycle);
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.dq, b.dq);
    EXPECT_EQ(a.q_des, b.q_des);
    EXPECT_EQ(a.dq_des, b.dq_des);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.u_cmd, b.u_cmd);
    EXPECT_EQ(a.u_model, b.u_model);
    EXPECT_EQ(a.u_meas, b.u_meas);
    EXPECT_EQ(a.u_robust, b.u_robust);
    EXPECT_EQ(a.s_norm, b.s_norm);
    EXPECT_EQ(a.w_norm, b.w_norm);
    ASSERT_EQ(a.parameter_count, b.parameter_count);
    for (int p = 0; p < a.parameter_count; ++p) EXPECT_EQ(a.parameters[p], b.parameters[p]);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.flags, b.flags);
}

// This process's station name for the scope (db::stationName() reads $EXOREHAB_STATION).
class StationName {
  public:
    explicit StationName(const char* name) { ::setenv("EXOREHAB_STATION", name, 1); }
    ~StationName() { ::unsetenv("EXOREHAB_STATION"); }
    StationName(const StationName&) = delete;
    StationName& operator=(const StationName&) = delete;
};

inline Subject subjectS2(const std::string& code = "S2-0001") {
    Subject s;
    s.code = code;
    s.sex = 'M';
    s.birth_year = 1980;
    s.body_mass_kg = 95.0;
    s.height_m = 1.88;
    return s;
}

// A session row of a new subject S2-0001 (the paper's exercise, nn-itsm on the simulator),
// for the recorder's tests to write into; its id.
inline std::int64_t beginSession(Database& db) {
    SessionStart start;
    start.subject_id = SubjectRepository(db.connection()).add(subjectS2(), deviceLimits());
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    start.backend = "sim";
    return SessionRepository(db.connection()).begin(start);
}

}  // namespace exo::db::test
