#include "db/migration_accounts.h"

#include "db/audit_user.h"
#include "db/statement.h"

namespace exo::db {

void addAccountsAndAudit(Connection& c) {
    c.exec(R"sql(
CREATE TABLE account (
  id              INTEGER PRIMARY KEY,
  user_name       TEXT NOT NULL UNIQUE,
  display_name    TEXT NOT NULL,
  role            TEXT NOT NULL CHECK (role IN ('admin', 'therapist')),
  password_hash   TEXT,  -- libsodium's encoded Argon2id (salt and cost inside); NULL: no login
  disabled        INTEGER NOT NULL DEFAULT 0 CHECK (disabled IN (0, 1)),
  failed_attempts INTEGER NOT NULL DEFAULT 0,  -- in a row, since the last login
  locked_until    TEXT,                        -- ISO-8601 UTC; NULL: not locked
  created_at      TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
-- Who ran each session; sessions from before accounts name the pseudo-user.
ALTER TABLE session ADD COLUMN user_id INTEGER REFERENCES account(id);
CREATE TABLE audit (
  id           INTEGER PRIMARY KEY,
  t_utc        TEXT NOT NULL,     -- ISO-8601, ms
  user_id      INTEGER REFERENCES account(id),  -- NULL: a name that is no account
  user_name    TEXT NOT NULL,
  action       TEXT NOT NULL,     -- db/audit_actions.h
  object_type  TEXT NOT NULL,
  object_id    TEXT NOT NULL,
  subject_code TEXT,              -- the subject it concerns, if any
  changes      TEXT NOT NULL,     -- JSON
  prev_hash    TEXT NOT NULL,     -- the row before's hash (the first: 64 zeros)
  hash         TEXT NOT NULL      -- SHA-256 over this row's content and prev_hash
);
-- The chain's head, beside the chain: rows removed from the end no longer reach it.
CREATE TABLE audit_head (
  id      INTEGER PRIMARY KEY CHECK (id = 1),
  last_id INTEGER NOT NULL,
  hash    TEXT NOT NULL
);
INSERT INTO audit_head (id, last_id, hash)
  VALUES (1, 0, '0000000000000000000000000000000000000000000000000000000000000000');
CREATE TRIGGER audit_append_only_update BEFORE UPDATE ON audit
BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: its rows cannot be changed'); END;
CREATE TRIGGER audit_append_only_delete BEFORE DELETE ON audit
BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: its rows cannot be removed'); END;
CREATE TRIGGER audit_append_at_head BEFORE INSERT ON audit
  WHEN NEW.prev_hash IS NOT (SELECT hash FROM audit_head WHERE id = 1)
    OR NEW.id <= (SELECT last_id FROM audit_head WHERE id = 1)
BEGIN SELECT RAISE(ABORT, 'an audit row must follow the head of the chain'); END;
CREATE TRIGGER audit_head_moves AFTER INSERT ON audit
BEGIN UPDATE audit_head SET last_id = NEW.id, hash = NEW.hash WHERE id = 1; END;
CREATE TRIGGER audit_head_follows_chain BEFORE UPDATE ON audit_head
  WHEN NEW.last_id IS NOT (SELECT max(id) FROM audit)
    OR NEW.hash IS NOT (SELECT hash FROM audit WHERE id = NEW.last_id)
BEGIN SELECT RAISE(ABORT, 'the audit head only follows the last audit row'); END;
CREATE TRIGGER audit_head_kept BEFORE DELETE ON audit_head
BEGIN SELECT RAISE(ABORT, 'the audit head cannot be removed'); END;
)sql");
    c.prepare(
         "INSERT INTO account (id, user_name, display_name, role, password_hash, disabled) "
         "VALUES (?, ?, ?, 'admin', NULL, 1)")
        .bind(1, kBeforeAccountsUserId)
        .bind(2, kBeforeAccountsUserName)
        .bind(3, kBeforeAccountsDisplayName)
        .run();
    c.prepare("UPDATE session SET user_id = ?").bind(1, kBeforeAccountsUserId).run();
}

}  // namespace exo::db
