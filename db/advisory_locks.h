#pragma once
// PostgreSQL's advisory locks as ExoRehab uses them, in the two-key form: the first key says
// what kind of thing is locked, in a range of our own ("EXO" and a letter, so another
// application on the same server is unlikely to collide with us), the second which one.
// Transaction-scoped (pg_advisory_xact_lock) for the audit chain's head; session-scoped
// (pg_try_advisory_lock) for a subject or a device in a session, which the server releases
// when the station's connection dies (db/session_locks.h).
#include <cstdint>

namespace exo::db {

enum class AdvisoryLock : std::int32_t {
    AuditChain = 0x45584F41,  // "EXOA"; second key 0
    Subject = 0x45584F53,     // "EXOS"; second key the subject's id
    Drive = 0x45584F44,       // "EXOD"; second key a hash of the drive's identity
};

}  // namespace exo::db
