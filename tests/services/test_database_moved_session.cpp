// A recorded session whose database file is removed while it runs: it stops smoothly with
// the reason, keeps everything in a rescue file, and import-rescue brings it back.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "db/rescue_import.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "db/weights_repository.h"
#include "service_test_support.h"

namespace exo {
namespace {

// Removes the database file and its -wal and -shm once the session reaches `at` seconds
// (on the recorder's thread, between two samples: the loop does not wait for it).
class RemovingListener final : public services::SessionListener {
  public:
    RemovingListener(std::string path, double at) : path_(std::move(path)), at_(at) {}
    void onSample(const TelemetrySample& s) override {
        last_t = s.t;
        if (removed || s.t < at_) return;
        for (const char* suffix : {"", "-wal", "-shm"}) ::unlink((path_ + suffix).c_str());
        removed = true;
    }
    void onEvent(const SessionEvent&) override {}
    bool removed = false;
    double last_t = 0.0;

  private:
    std::string path_;
    double at_;
};

// verifies: RC-32
TEST(SessionService, ARemovedDatabaseStopsTheSessionAndItsDataIsRescued) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("exorehab-service-moved-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "clinic.sqlite").string();
    services::RecordedReport r;
    std::vector<std::uint8_t> learned;
    std::unique_ptr<Controller> controller;
    RemovingListener listener(path, 3.0);
    {
        db::Database database(path);
        db::Subject subject;
        subject.code = "P-0002";
        subject.birth_year = 1975;
        subject.body_mass_kg = 70.0;
        subject.height_m = 1.70;
        db::SubjectRepository(database.connection()).add(subject, PlantParams{}.limits);
        // A small ring: the free-running loop can be at most ~4 s of samples ahead of the
        // recorder, so the stop the recorder asks for comes well before the end.
        const std::string config = (dir / "small-ring.yaml").string();
        std::ofstream(config) << "session:\n  telemetry_capacity: 4096\n";
        services::RunRequest base;
        base.duration = 30.0;
        base.config_path = config;
        const services::StoredRun stored =
            services::resolveStoredRun(database, "P-0002", "paper", base);
        controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "test";
        services::SessionControl control;
        r = services::runRecordedSession(database, stored, db::WeightsChoice::scratch(),
                                         *controller, options, control, &listener);
        learned = controller->saveLearnedState();
    }
    ASSERT_TRUE(listener.removed);
    // The application stopped it itself: ended early, with the recording's failure as reason.
    EXPECT_EQ(r.recorded.status, db::SessionStatus::EndedEarly);
    ASSERT_TRUE(r.recorded.end_cause.has_value());
    EXPECT_EQ(r.recorded.end_cause->code, db::EndCode::RecordingFailed);
    EXPECT_NE(r.recorded.end_reason.find("the database file was removed or replaced"),
              std::string::npos)
        << r.recorded.end_reason;
    EXPECT_NE(r.recorded.end_reason.find("stopped because recording failed"), std::string::npos)
        << r.recorded.end_reason;
    // A smooth stop long before the 30 s of the exercise, not an emergency stop.
    EXPECT_FALSE(r.session.aborted()) << r.session.end_reason;
    EXPECT_LT(listener.last_t, 20.0);
    EXPECT_FALSE(r.recorded.saved_weights.has_value());
    ASSERT_FALSE(r.recorded.rescue_path.empty());
    ASSERT_TRUE(std::filesystem::exists(r.recorded.rescue_path));
    EXPECT_EQ(r.recorded.recorder.samples_lost, 0u);

    // Every sample the session produced is in the rescue file and comes back.
    db::Database fresh(path);
    const db::RescueImport imported =
        db::importRescue(fresh, r.recorded.rescue_path, PlantParams{}.limits);
    EXPECT_TRUE(imported.subject_created);
    EXPECT_EQ(static_cast<std::uint64_t>(imported.samples), r.recorded.recorder.samples_rescued);
    const auto back = db::TelemetryLogReader(fresh.connection()).readAll(imported.session_id);
    ASSERT_FALSE(back.empty());
    EXPECT_EQ(back.front().cycle, 0u);
    EXPECT_EQ(back.back().t, listener.last_t);
    EXPECT_EQ(back.size(), back.back().cycle + 1);  // no gap
    ASSERT_EQ(imported.weights_version, std::optional<int>(1)) << imported.weights_refused;
    const db::SessionRecord row =
        db::SessionRepository(fresh.connection()).get(imported.session_id);
    EXPECT_EQ(row.status, db::SessionStatus::EndedEarly);  // as it ended
    EXPECT_NE(row.metrics_json->find("rms"), std::string::npos) << *row.metrics_json;
    const auto weights = db::WeightsRepository(fresh.connection()).list(row.subject_id);
    ASSERT_EQ(weights.size(), 1u);
    EXPECT_EQ(weights[0].blob, learned);
    // Kept, but a rescued session did not complete: not offered by default.
    const services::WeightsOffer offer = services::offerWeights(
        fresh, db::SubjectRepository(fresh.connection()).getByCode("P-0002"), *controller);
    EXPECT_FALSE(offer.match.has_value());
    ASSERT_EQ(offer.unfinished.size(), 1u);
    EXPECT_EQ(offer.unfinished[0].session_id, std::optional<std::int64_t>(imported.session_id));
    EXPECT_EQ(offer.unfinished[0].session_status, db::SessionStatus::EndedEarly);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exo
