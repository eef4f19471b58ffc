#include "services/accounts/password_hash.h"

#include <array>
#include <stdexcept>

#include <sodium.h>

namespace exo::accounts {
namespace {

void initSodium() {
    // Thread-safe and idempotent in libsodium; < 0 only when the library cannot work at all.
    if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

}  // namespace

std::string hashPassword(const std::string& password, PasswordCost cost) {
    initSodium();
    std::array<char, crypto_pwhash_STRBYTES> out{};
    if (crypto_pwhash_str_alg(out.data(), password.data(), password.size(), cost.ops,
                              cost.memory_bytes, crypto_pwhash_ALG_ARGON2ID13) != 0) {
        throw std::runtime_error("hashing the password failed: out of memory");
    }
    return std::string(out.data());
}

bool verifyPassword(const std::string& encoded, const std::string& password) {
    initSodium();
    if (encoded.empty() || encoded.size() >= crypto_pwhash_STRBYTES) return false;
    return crypto_pwhash_str_verify(encoded.c_str(), password.data(), password.size()) == 0;
}

bool needsRehash(const std::string& encoded, PasswordCost cost) {
    initSodium();
    return crypto_pwhash_str_needs_rehash(encoded.c_str(), cost.ops, cost.memory_bytes) != 0;
}

}  // namespace exo::accounts
