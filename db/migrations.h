#pragma once
// The schema, as an ordered list of migrations: migration N takes a file from
// PRAGMA user_version N-1 to N, in one transaction, so a failure leaves the file at
// N-1. The first also stamps PRAGMA application_id, which tells our files from others.
#include <cstdint>
#include <functional>
#include <span>

#include "db/connection.h"

namespace exo::db {

inline constexpr std::int32_t kApplicationId = 0x45584F52;  // "EXOR"

struct Migration {
    int version;
    const char* description;
    std::function<void(Connection&)> apply;
};

std::span<const Migration> migrations();
int latestSchemaVersion();

// Applies the migrations above the file's version, up to `target` (tests build
// earlier versions with it). Returns the version the file is at afterwards.
int migrate(Connection& connection, int target = latestSchemaVersion());

}  // namespace exo::db
