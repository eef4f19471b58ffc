#include "db/telemetry_compaction.h"

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/statement.h"
#include "db/telemetry_chunk_codec.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

std::vector<std::uint8_t> rewritten(std::span<const std::uint8_t> old_blob) {
    const std::vector<TelemetrySample> samples = decodeTelemetryChunk(old_blob);
    std::vector<std::uint8_t> blob = encodeTelemetryChunk(samples);
    const std::vector<TelemetrySample> back = decodeTelemetryChunk(blob);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!sameStoredBits(samples[i], back[i])) {
            throw DbError(fmt::format(
                "the layout {} chunk does not read back the same (sample {}); left as it is",
                kTelemetryLayoutVersion, i));
        }
    }
    return blob;
}

}  // namespace

std::int64_t chunksToCompact(Connection& c) {
    return c.queryInt(fmt::format("SELECT count(*) FROM telemetry_chunk WHERE layout_version < {}",
                                  kTelemetryLayoutVersion));
}

CompactionProgress compactTelemetry(Connection& c, const CompactionOptions& options) {
    CompactionProgress progress;
    progress.chunks_left = chunksToCompact(c);
    const int batch = options.batch_chunks > 0 ? options.batch_chunks : 1;
    std::int64_t after_id = 0;  // refused chunks stay old: walk on by id, not from the start
    for (;;) {
        Transaction tx(c);
        Statement select = c.prepare(
            fmt::format("SELECT id, session_id, seq, sample_count, data FROM telemetry_chunk "
                        "WHERE layout_version < {} AND id > ? ORDER BY id LIMIT ?",
                        kTelemetryLayoutVersion));
        select.bind(1, after_id).bind(2, batch);
        Statement update =
            c.prepare("UPDATE telemetry_chunk SET data = ?, layout_version = ? WHERE id = ?");
        int rows = 0;
        CompactionProgress next = progress;
        while (select.step()) {
            ++rows;
            after_id = select.getInt(0);
            const std::vector<std::uint8_t> old_blob = select.getBlob(4);
            std::vector<std::uint8_t> blob;
            try {
                blob = rewritten(old_blob);
            } catch (const DbError& e) {
                next.refused.push_back(fmt::format("session {}, chunk {}: {}", select.getInt(1),
                                                   select.getInt(2), e.what()));
                continue;
            }
            update.reset();
            update.bind(1, std::span<const std::uint8_t>(blob));
            update.bind(2, static_cast<int>(kTelemetryLayoutVersion)).bind(3, after_id);
            update.run();
            ++next.chunks_rewritten;
            next.samples_rewritten += select.getInt(3);
            next.bytes_before += static_cast<std::int64_t>(old_blob.size());
            next.bytes_after += static_cast<std::int64_t>(blob.size());
        }
        next.chunks_left = progress.chunks_left -
                           (next.chunks_rewritten - progress.chunks_rewritten) -
                           static_cast<std::int64_t>(next.refused.size() - progress.refused.size());
        if (rows == 0) break;
        if (options.before_commit) options.before_commit(next);
        tx.commit();
        progress = std::move(next);  // counted once committed
        if (options.after_batch && !options.after_batch(progress)) break;
        if (rows < batch) break;
    }
    return progress;
}

}  // namespace exo::db
