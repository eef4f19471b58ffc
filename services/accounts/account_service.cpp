#include "services/accounts/account_service.h"

#include <regex>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/account_repository.h"
#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/audit_user.h"
#include "db/transaction.h"
#include "db/utc_time.h"
#include "services/accounts/password_policy.h"

namespace exo::accounts {
namespace {

namespace action = db::audit_action;

Actor actorOf(const db::AccountRow& row) {
    return Actor{row.id, row.user_name, row.display_name, parseRole(row.role)};
}

AccountInfo infoOf(const db::AccountRow& row) {
    AccountInfo info;
    info.id = row.id;
    info.user_name = row.user_name;
    info.display_name = row.display_name;
    info.role = parseRole(row.role);
    info.disabled = row.disabled;
    info.failed_attempts = row.failed_attempts;
    if (row.locked_until) info.locked_until = db::parseIsoUtc(*row.locked_until);
    info.created_at = row.created_at;
    return info;
}

[[noreturn]] void refuse(AccountProblem problem) { throw AccountRefused({std::move(problem)}); }

// Whole minutes left of a lock-out, rounded up: "locked for 1 more minute" until its end.
int minutesLeft(std::chrono::system_clock::time_point now,
                std::chrono::system_clock::time_point until) {
    return static_cast<int>(std::chrono::ceil<std::chrono::minutes>(until - now).count());
}

// A hash in libsodium's format with the cost of real ones and a salt and digest that no
// password gives: checking an unknown user's password against it costs what a real check
// costs, so the time of a refusal does not tell which names exist.
std::string decoyHash(PasswordCost cost) {
    return fmt::format("$argon2id$v=19$m={},t={},p=1$c29tZXNhbHRzb21lc2FsdA${}",
                       cost.memory_bytes / 1024, cost.ops, std::string(43, 'A'));
}

}  // namespace

void checkUserName(const std::string& user_name) {
    static const std::regex form(fmt::format(R"([A-Za-z0-9._-]{{1,{}}})", kMaxUserNameLength));
    if (!std::regex_match(user_name, form))
        refuse({AccountProblemCode::UserNameForm, user_name, 0, kMaxUserNameLength});
    if (user_name == db::kBeforeAccountsUserName)
        refuse({AccountProblemCode::UserNameReserved, user_name});
}

AccountService::AccountService(db::Connection& connection, Clock clock, PasswordCost cost)
    : c_(connection),
      clock_(std::move(clock)),
      clock_given_(static_cast<bool>(clock_)),
      cost_(cost) {
    if (!clock_) clock_ = [] { return std::chrono::system_clock::now(); };
}

std::optional<std::chrono::system_clock::time_point> AccountService::trailTime() const {
    if (clock_given_) return clock_();
    return std::nullopt;
}

bool AccountService::hasAccounts() const {
    return db::AccountRepository(c_).realAccountCount() > 0;
}

namespace {

// Records an account's creation; `by` is the administrator (or the new account itself).
void recordCreate(db::Connection& c, const db::AuditUser& by, const Actor& created,
                  std::optional<std::chrono::system_clock::time_point> at) {
    db::AuditRecord r =
        db::auditRecord(by, action::kAccountCreate, db::audit_object::kAccount, created.user_name);
    r.changes = nlohmann::json{{"user_name", {{"old", nullptr}, {"new", created.user_name}}},
                               {"display_name", {{"old", nullptr}, {"new", created.display_name}}},
                               {"role", {{"old", nullptr}, {"new", roleName(created.role)}}}}
                    .dump();
    r.at = at;
    db::audit::append(c, r);
}

Actor insertAccount(db::Connection& c, const std::string& user_name,
                    const std::string& display_name, Role role, const std::string& hash) {
    db::AccountRow row;
    row.user_name = user_name;
    row.display_name = display_name.empty() ? user_name : display_name;
    row.role = roleName(role);
    row.password_hash = hash;
    row.id = db::AccountRepository(c).insert(row);
    return actorOf(row);
}

void checkNewAccount(db::Connection& c, const std::string& user_name, const std::string& password) {
    checkUserName(user_name);
    if (db::AccountRepository(c).findByName(user_name))
        refuse({AccountProblemCode::UserNameTaken, user_name});
    checkPassword(user_name, password);
}

}  // namespace

Actor AccountService::createFirstAdmin(const std::string& user_name,
                                       const std::string& display_name,
                                       const std::string& password) {
    if (hasAccounts()) refuse({AccountProblemCode::FirstAdminExists});
    checkNewAccount(c_, user_name, password);
    const std::string hash = hashPassword(password, cost_);
    db::Transaction tx(c_);
    if (hasAccounts()) refuse({AccountProblemCode::FirstAdminExists});  // meanwhile
    const Actor admin = insertAccount(c_, user_name, display_name, Role::Admin, hash);
    recordCreate(c_, auditUser(admin), admin, trailTime());
    tx.commit();
    return admin;
}

Actor AccountService::addAccount(const Actor& by, const std::string& user_name,
                                 const std::string& display_name, Role role,
                                 const std::string& password) {
    require(by, Permission::ManageAccounts);
    checkNewAccount(c_, user_name, password);
    const std::string hash = hashPassword(password, cost_);
    db::Transaction tx(c_);
    const Actor created = insertAccount(c_, user_name, display_name, role, hash);
    recordCreate(c_, auditUser(by), created, trailTime());
    tx.commit();
    return created;
}

std::vector<AccountInfo> AccountService::list() const {
    std::vector<AccountInfo> out;
    for (const auto& row : db::AccountRepository(c_).list()) out.push_back(infoOf(row));
    return out;
}

AccountInfo AccountService::get(const std::string& user_name) const {
    const auto row = db::AccountRepository(c_).findByName(user_name);
    if (!row || row->id == db::kBeforeAccountsUserId)
        refuse({AccountProblemCode::NoSuchAccount, user_name});
    return infoOf(*row);
}

void AccountService::disable(const Actor& by, const std::string& user_name) {
    require(by, Permission::ManageAccounts);
    const AccountInfo target = get(user_name);
    if (target.id == by.user_id) refuse({AccountProblemCode::DisableOwnAccount, user_name});
    if (target.disabled) return;
    db::Transaction tx(c_);
    db::AccountRepository(c_).setDisabled(target.id, true);
    db::AuditRecord r = db::auditRecord(auditUser(by), action::kAccountDisable,
                                        db::audit_object::kAccount, user_name);
    r.changes = nlohmann::json{{"disabled", {{"old", false}, {"new", true}}}}.dump();
    r.at = trailTime();
    db::audit::append(c_, r);
    tx.commit();
}

void AccountService::changePassword(const Actor& by, const std::string& user_name,
                                    const std::string& new_password) {
    if (by.user_name != user_name) require(by, Permission::ManageAccounts);
    const AccountInfo target = get(user_name);
    checkPassword(user_name, new_password);
    const std::string hash = hashPassword(new_password, cost_);
    db::Transaction tx(c_);
    db::AccountRepository repo(c_);
    repo.setPasswordHash(target.id, hash);
    repo.setFailures(target.id, 0, std::nullopt);
    // The trail says that it changed, never what to.
    db::AuditRecord r = db::auditRecord(auditUser(by), action::kAccountPassword,
                                        db::audit_object::kAccount, user_name);
    r.at = trailTime();
    db::audit::append(c_, r);
    tx.commit();
}

LoginResult AccountService::login(const std::string& user_name, const std::string& password,
                                  const std::string& via) {
    const auto now = clock_();
    db::AccountRepository repo(c_);
    auto row = repo.findByName(user_name);
    if (row && row->id == db::kBeforeAccountsUserId) row.reset();  // it cannot log in
    const auto record = [&](const char* what, nlohmann::json changes) {
        db::AuditRecord r;
        // A name that is no account is not kept: it may be a password typed in the wrong field.
        const std::string name = row ? user_name : std::string(kUnknownUserName);
        if (row) r.user_id = row->id;
        r.user_name = name;
        r.action = what;
        r.object_type = db::audit_object::kAccount;
        r.object_id = name;
        changes["via"] = via;
        r.changes = changes.dump();
        r.at = trailTime();
        db::audit::append(c_, r);
    };
    LoginResult out;
    if (row && row->locked_until) {
        const auto until = db::parseIsoUtc(*row->locked_until);
        if (until && now < *until) {
            out.outcome = LoginOutcome::LockedOut;
            out.locked_until = until;
            out.minutes_left = minutesLeft(now, *until);
            out.message = fmt::format(
                "user '{}' is locked out after {} failed attempts until {} (UTC): try again "
                "then, or ask an administrator to set a new password",
                user_name, kMaxFailedLogins, *row->locked_until);
            record(action::kLoginFailed, {{"reason", "locked out"}});
            return out;
        }
    }
    const bool matches = verifyPassword(row ? row->password_hash : decoyHash(cost_), password);
    if (!row) {
        out.outcome = LoginOutcome::UnknownUser;
        out.message = fmt::format("wrong user name or password for '{}'", user_name);
        record(action::kLoginFailed, {{"reason", "unknown user"}});
        return out;
    }
    if (!matches) {
        db::Transaction tx(c_);
        const int failures = row->failed_attempts + 1;
        if (failures >= kMaxFailedLogins) {
            const auto until = now + kLockoutDuration;
            repo.setFailures(row->id, 0, db::isoUtc(until));
            out.outcome = LoginOutcome::LockedOut;
            out.locked_until = until;
            out.minutes_left = minutesLeft(now, until);
            out.message = fmt::format(
                "wrong user name or password for '{}': {} failed attempts, the account is "
                "locked for {} minutes, until {} (UTC)",
                user_name, failures, kLockoutDuration.count(), db::isoUtc(until));
            record(action::kLoginFailed, {{"reason", "wrong password"}});
            record(action::kLockout,
                   {{"failed_attempts", failures}, {"locked_until", db::isoUtc(until)}});
        } else {
            repo.setFailures(row->id, failures, std::nullopt);
            out.outcome = LoginOutcome::WrongPassword;
            out.attempts_left = kMaxFailedLogins - failures;
            out.message = fmt::format(
                "wrong user name or password for '{}' ({} attempt{} left before a "
                "{}-minute lock-out)",
                user_name, out.attempts_left, out.attempts_left == 1 ? "" : "s",
                kLockoutDuration.count());
            record(action::kLoginFailed, {{"reason", "wrong password"}});
        }
        tx.commit();
        return out;
    }
    if (row->disabled) {
        out.outcome = LoginOutcome::Disabled;
        out.message = fmt::format("the account '{}' is disabled: ask an administrator", user_name);
        record(action::kLoginFailed, {{"reason", "disabled"}});
        return out;
    }
    db::Transaction tx(c_);
    repo.setFailures(row->id, 0, std::nullopt);
    if (needsRehash(row->password_hash, cost_))
        repo.setPasswordHash(row->id, hashPassword(password, cost_));
    record(action::kLogin, nlohmann::json::object());
    tx.commit();
    out.outcome = LoginOutcome::Ok;
    out.actor = actorOf(*row);
    out.message = fmt::format("logged in as '{}' ({})", user_name, roleTitle(out.actor->role));
    return out;
}

void AccountService::logout(const Actor& actor) {
    db::AuditRecord r = db::auditRecord(auditUser(actor), action::kLogout,
                                        db::audit_object::kAccount, actor.user_name);
    r.at = trailTime();
    db::audit::append(c_, r);
}

void AccountService::recordLock(const Actor& actor) {
    db::AuditRecord r = db::auditRecord(auditUser(actor), action::kLock, db::audit_object::kAccount,
                                        actor.user_name);
    r.at = trailTime();
    db::audit::append(c_, r);
}

void AccountService::require(const Actor& actor, Permission p) const {
    accounts::require(actor, p);
}

}  // namespace exo::accounts
