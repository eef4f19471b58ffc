// Telemetry layout 3 on real sessions (simulated through the services, as recorded): every
// chunk reads back bit for bit, in layout 3 and from layout 2 rewritten, for the paper's
// protocol with NN-ITSM and with Berghuis (14 parameters), and with a noisy velocity.
#include <string>

#include <gtest/gtest.h>

#include "db/telemetry_chunk_codec.h"
#include "service_test_support.h"

namespace exo {
namespace {

void expectEveryChunkBack(const std::vector<TelemetrySample>& all) {
    ASSERT_GT(all.size(), 1000u);
    for (std::size_t first = 0; first < all.size(); first += 1000) {
        const std::span<const TelemetrySample> chunk(
            all.data() + first, std::min<std::size_t>(1000, all.size() - first));
        const auto v3 = db::decodeTelemetryChunk(db::encodeTelemetryChunk(chunk));
        const auto v2 = db::decodeTelemetryChunk(db::encodeTelemetryChunk(chunk, 2));
        ASSERT_EQ(v3.size(), chunk.size());
        for (std::size_t i = 0; i < chunk.size(); ++i) {
            ASSERT_TRUE(db::sameStoredBits(chunk[i], v3[i])) << "sample " << first + i;
            ASSERT_TRUE(db::sameStoredBits(v2[i], v3[i])) << "sample " << first + i;
        }
    }
}

std::vector<TelemetrySample> record(services::RunRequest request) {
    request.subject = "s2";
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    test::CollectingListener collect;
    test::simulate(run, *controller, {}, &collect);
    return collect.samples;
}

TEST(TelemetryLayoutSessions, PaperProtocolWithNnItsm) {
    services::RunRequest request;
    request.duration = 12.0;
    expectEveryChunkBack(record(request));
}

TEST(TelemetryLayoutSessions, PaperProtocolWithBerghuis) {
    services::RunRequest request;
    request.duration = 12.0;
    request.config_path = std::string(EXOREHAB_RESOURCE_DIR) + "/config/berghuis-exo.yaml";
    const auto samples = record(request);
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.back().parameter_count, 14);
    expectEveryChunkBack(samples);
}

// Measurement noise on the velocity: the least predictable signals a session has.
TEST(TelemetryLayoutSessions, NoisyVelocity) {
    services::RunRequest request;
    request.duration = 6.0;
    request.velocity_noise = 0.005;
    expectEveryChunkBack(record(request));
}

}  // namespace
}  // namespace exo
