#pragma once
// Password hashes: Argon2id through libsodium's crypto_pwhash. The stored text is
// libsodium's encoded string ("$argon2id$v=19$m=...,t=...,p=1$SALT$HASH"): it carries
// its own random salt and the cost it was made with, so a later change of cost still
// verifies the old hashes. The password itself is never kept.
#include <cstddef>
#include <cstdint>
#include <string>

namespace exo::accounts {

// Argon2id's cost: passes over memory (t) and memory (m).
struct PasswordCost {
    unsigned long long ops = 0;
    std::size_t memory_bytes = 0;
};

// The cost of a login on a station: chosen for a login of a few hundred ms (measured by
// BM_PasswordVerify in tests/bench/bench_accounts.cpp; the figure is in the README), long
// enough to make guessing slow, short enough for a therapist logging in.
inline constexpr PasswordCost kLoginCost{2, 32u * 1024u * 1024u};
// libsodium's minimum, for tests only: fast, and nothing stored with it outlives a test.
inline constexpr PasswordCost kTestCost{1, 8u * 1024u};

// Throws std::runtime_error when libsodium cannot hash (out of memory).
std::string hashPassword(const std::string& password, PasswordCost cost = kLoginCost);
// Whether `password` matches `encoded` (a hashPassword result); false for a malformed one.
bool verifyPassword(const std::string& encoded, const std::string& password);
// Whether `encoded` was made with another cost than `cost` (then rehash at the next login).
bool needsRehash(const std::string& encoded, PasswordCost cost);

}  // namespace exo::accounts
