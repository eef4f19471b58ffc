// The 1 kHz log's chunk layouts side by side, in one run: bytes a sample (and MB per 10 min
// of session), encode and decode samples/s on one core, for real sessions simulated here
// (free-running, subject s2, the paper's protocol): NN-ITSM with the default config, and
// Berghuis with its 14 parameters (resources/config/berghuis-exo.yaml). `v2` is the layout
// written before layout 3; the v3 steps switch on one part of its encoding after another, so
// the figures say what each bought:
//   raw         zstd over the columns' bytes, shuffled, no prediction
//   +predict    + per column the best of difference orders 1-4 and XOR with the previous
//   +hints      + XOR with a prediction from other columns (u_cmd = u_model + u_robust...)
//   +quantum    + integers times a resolution (encoder readings): layout 3 as written
//   noshuffle   layout 3 without byte shuffling;   zstdN: layout 3 at zstd level N
//   build/tests/bench/exorehab_db_bench --benchmark_filter='Chunk'
// BM_ColumnCost: what each group of columns costs in layout 3 (--benchmark_filter=ColumnCost).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "db/telemetry_chunk_codec.h"
#include "db/telemetry_chunk_v3.h"
#include "paper_session_samples.h"

namespace {

using namespace exo;

constexpr std::size_t kChunk = 1000;  // the recorder's samples per chunk

const std::vector<TelemetrySample>& session(int which) {
    static const std::vector<TelemetrySample> nn_itsm = bench::simulatePaperSession();
    static const std::vector<TelemetrySample> berghuis =
        bench::simulatePaperSession("/config/berghuis-exo.yaml");
    return which == 0 ? nn_itsm : berghuis;
}
const char* sessionName(int which) { return which == 0 ? "nn-itsm" : "berghuis"; }

std::vector<std::span<const TelemetrySample>> chunks(const std::vector<TelemetrySample>& all) {
    std::vector<std::span<const TelemetrySample>> out;
    for (std::size_t i = 0; i < all.size(); i += kChunk) {
        out.emplace_back(all.data() + i, std::min(kChunk, all.size() - i));
    }
    return out;
}

// Layout 3 with parts of its encoding switched off (all decode alike); step 0 is layout 2.
std::vector<std::uint8_t> encodeStep(std::span<const TelemetrySample> chunk, int step) {
    if (step == 0) return db::encodeTelemetryChunk(chunk, 2);
    db::v3::EncodeOptions o;
    o.choices.predict = step >= 2;
    o.choices.hints = step >= 3;
    o.choices.quantum = step >= 4;
    if (step == 5) o.choices.shuffle = false;
    if (step >= 6) o.zstd_level = std::array{1, 6, 9, 19}[static_cast<std::size_t>(step - 6)];
    return db::v3::encode(chunk, o);
}
const char* stepName(int step) {
    return std::array{"v2",           "v3:raw",   "v3:+predict", "v3:+hints", "v3:+quantum",
                      "v3:noshuffle", "v3:zstd1", "v3:zstd6",    "v3:zstd9",  "v3:zstd19"}
        [static_cast<std::size_t>(step)];
}

void sizeCounters(benchmark::State& state, double bytes, double samples) {
    state.counters["bytes_per_sample"] = bytes / samples;
    state.counters["MB_per_10min"] = bytes / samples * 600000.0 / 1e6;
}

// Encodes the whole session chunk by chunk: its size, and samples encoded a second.
void BM_ChunkEncode(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const int step = static_cast<int>(state.range(1));
    state.SetLabel(std::string(sessionName(which)) + " " + stepName(step));
    const auto& all = session(which);
    const auto parts = chunks(all);
    double bytes = 0.0;
    for (auto _ : state) {
        bytes = 0.0;
        for (const auto& c : parts) bytes += static_cast<double>(encodeStep(c, step).size());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * all.size()));
    sizeCounters(state, bytes, static_cast<double>(all.size()));
}
BENCHMARK(BM_ChunkEncode)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}})
    ->Unit(benchmark::kMillisecond);

// Decodes the whole session (layout 2 or 3 as written): samples decoded a second.
void BM_ChunkDecode(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const int step = static_cast<int>(state.range(1));
    state.SetLabel(std::string(sessionName(which)) + " " + stepName(step));
    const auto& all = session(which);
    std::vector<std::vector<std::uint8_t>> blobs;
    double bytes = 0.0;
    for (const auto& c : chunks(all)) {
        blobs.push_back(encodeStep(c, step));
        bytes += static_cast<double>(blobs.back().size());
    }
    std::size_t checked = 0;
    for (const auto& b : blobs) checked += db::decodeTelemetryChunk(b).size();
    if (checked != all.size()) state.SkipWithError("a chunk did not decode to its samples");
    for (auto _ : state) {
        for (const auto& b : blobs) benchmark::DoNotOptimize(db::decodeTelemetryChunk(b).data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * all.size()));
    sizeCounters(state, bytes, static_cast<double>(all.size()));
}
BENCHMARK(BM_ChunkDecode)->ArgsProduct({{0, 1}, {0, 4}})->Unit(benchmark::kMillisecond);

// What each group of columns costs in layout 3: the session's size minus its size with the
// group made free (set to zero, or to what the other columns imply), in bytes a sample. Says
// where the bytes go, so what a smaller log would have to stop storing.
struct ColumnGroup {
    const char* name;
    void (*make_free)(TelemetrySample&);
};
constexpr std::array kColumnGroups{
    ColumnGroup{"q", [](TelemetrySample& s) { s.q.setZero(); }},
    ColumnGroup{"dq", [](TelemetrySample& s) { s.dq.setZero(); }},
    ColumnGroup{"q_des+dq_des",
                [](TelemetrySample& s) {
                    s.q_des.setZero();
                    s.dq_des.setZero();
                }},
    ColumnGroup{"u_model+u_robust+u_cmd+u+u_meas",
                [](TelemetrySample& s) {
                    s.u_model.setZero();
                    s.u_robust.setZero();
                    s.u_cmd.setZero();
                    s.u.setZero();
                    s.u_meas.setZero();
                }},
    ColumnGroup{"s_norm", [](TelemetrySample& s) { s.s_norm = 0.0; }},
    ColumnGroup{"w_norm", [](TelemetrySample& s) { s.w_norm = 0.0; }},
    ColumnGroup{"parameters", [](TelemetrySample& s) { s.parameters.fill(0.0); }},
};

double layout3Bytes(const std::vector<TelemetrySample>& all, void (*make_free)(TelemetrySample&)) {
    double bytes = 0.0;
    for (std::size_t i = 0; i < all.size(); i += kChunk) {
        std::vector<TelemetrySample> chunk(
            all.begin() + static_cast<std::ptrdiff_t>(i),
            all.begin() + static_cast<std::ptrdiff_t>(std::min(i + kChunk, all.size())));
        if (make_free != nullptr) {
            for (auto& s : chunk) make_free(s);
        }
        bytes += static_cast<double>(db::encodeTelemetryChunk(chunk, 3).size());
    }
    return bytes;
}

void BM_ColumnCost(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0));
    const ColumnGroup& group = kColumnGroups[static_cast<std::size_t>(state.range(1))];
    state.SetLabel(std::string(sessionName(which)) + " " + group.name);
    const auto& all = session(which);
    double cost = 0.0;
    for (auto _ : state) {
        cost = layout3Bytes(all, nullptr) - layout3Bytes(all, group.make_free);
    }
    state.counters["bytes_per_sample"] = cost / static_cast<double>(all.size());
}
BENCHMARK(BM_ColumnCost)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4, 5, 6}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
