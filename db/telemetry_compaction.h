#pragma once
// Rewrites the chunks of older telemetry layouts (1, 2) in the current one (3), in batches,
// one transaction each: an interruption (even SIGKILL) loses nothing, and running it again
// carries on where it stopped (the chunks left are those still of an older layout). Every
// rewritten chunk is decoded again and compared bit for bit with the original before it is
// stored. `exorehab-cli db compact` runs it; a GUI may too (it takes the write lock per batch
// only, so a session can record meanwhile).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db {

struct CompactionProgress {
    std::int64_t chunks_rewritten = 0;
    std::int64_t samples_rewritten = 0;
    std::int64_t bytes_before = 0;  // of the rewritten chunks' data
    std::int64_t bytes_after = 0;
    std::int64_t chunks_left = 0;  // of an older layout when it started, not yet rewritten
    // Chunks that do not decode, left as they are: "session S, chunk Q: reason".
    std::vector<std::string> refused;
};

struct CompactionOptions {
    int batch_chunks = 100;  // per transaction
    // After each committed batch (e.g. to print progress, or to stop: return false).
    std::function<bool(const CompactionProgress&)> after_batch;
    // Inside each batch's transaction, just before its commit (tests interrupt there).
    std::function<void(const CompactionProgress&)> before_commit;
};

CompactionProgress compactTelemetry(Connection& connection, const CompactionOptions& options = {});

// How many chunks are of an older layout than the current one.
std::int64_t chunksToCompact(Connection& connection);

}  // namespace exo::db
