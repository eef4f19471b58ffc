#pragma once
// Local accounts: the first administrator, adding and disabling accounts, passwords,
// logging in (with the lock-out after repeated failures), logging out and the idle lock,
// and the permission check. Every change and every login attempt goes into the audit
// trail. Qt-free: the CLI and the GUI share it.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "db/connection.h"
#include "services/accounts/account_problem.h"
#include "services/accounts/actor.h"
#include "services/accounts/password_hash.h"
#include "services/accounts/permission_denied.h"
#include "services/accounts/role.h"

namespace exo::accounts {

using Clock = std::function<std::chrono::system_clock::time_point()>;

// How the trail names a failed login with a user name that is no account.
inline constexpr const char* kUnknownUserName = "(unknown)";

// Failed attempts in a row that lock an account, and for how long.
inline constexpr int kMaxFailedLogins = 5;
inline constexpr std::chrono::minutes kLockoutDuration{5};

struct AccountInfo {
    std::int64_t id = 0;
    std::string user_name;
    std::string display_name;
    Role role = Role::Therapist;
    bool disabled = false;
    int failed_attempts = 0;  // since the last successful login
    std::optional<std::chrono::system_clock::time_point> locked_until;
    std::string created_at;  // ISO-8601 UTC
};

enum class LoginOutcome { Ok, WrongPassword, LockedOut, Disabled, UnknownUser };

struct LoginResult {
    LoginOutcome outcome = LoginOutcome::UnknownUser;
    std::optional<Actor> actor;                                         // when Ok
    std::optional<std::chrono::system_clock::time_point> locked_until;  // when LockedOut
    int minutes_left = 0;   // when LockedOut: whole minutes until locked_until, rounded up
    int attempts_left = 0;  // when WrongPassword: before the lock-out
    std::string message;    // plain English, for the CLI and logs

    bool ok() const noexcept { return outcome == LoginOutcome::Ok; }
};

class AccountService {
  public:
    // `clock`: the time of lock-outs and trail rows (tests); empty: the system clock for
    // lock-outs, and the trail's own time for its rows (the server's clock on a server).
    explicit AccountService(db::Connection& connection, Clock clock = {},
                            PasswordCost cost = kLoginCost);

    // Whether any real account exists (the "before accounts" pseudo-user does not count).
    bool hasAccounts() const;
    // The first administrator, on a database without a real account; no acting user.
    // Throws AccountRefused (a std::invalid_argument; FirstAdminExists when an account
    // exists) for a bad name or password.
    Actor createFirstAdmin(const std::string& user_name, const std::string& display_name,
                           const std::string& password);
    // Throws PermissionDenied unless `by` manages accounts; AccountRefused for a name in use
    // or a bad name or password.
    Actor addAccount(const Actor& by, const std::string& user_name, const std::string& display_name,
                     Role role, const std::string& password);
    // The real accounts, by name.
    std::vector<AccountInfo> list() const;
    // Throws AccountRefused (NoSuchAccount) for an unknown name.
    AccountInfo get(const std::string& user_name) const;
    // Disabled accounts cannot log in; they stay, as the audit trail names them. Refuses to
    // disable oneself (so the acting administrator always remains: never none left).
    void disable(const Actor& by, const std::string& user_name);
    // One's own password: any role; another's: an administrator. Clears a lock-out.
    void changePassword(const Actor& by, const std::string& user_name,
                        const std::string& new_password);
    // Checks the password (an unknown user name costs the same time as a wrong password),
    // counts failures, locks the account for kLockoutDuration after kMaxFailedLogins in a
    // row, and records the attempt. `via`: where from ("cli", "gui"), for the trail.
    LoginResult login(const std::string& user_name, const std::string& password,
                      const std::string& via = "gui");
    void logout(const Actor& actor);
    // The idle lock screen came up over the actor's window.
    void recordLock(const Actor& actor);
    // Throws PermissionDenied unless the actor's role allows `p`.
    void require(const Actor& actor, Permission p) const;

  private:
    // What the trail rows are timed with: the given clock, else none (the trail's own).
    std::optional<std::chrono::system_clock::time_point> trailTime() const;

    db::Connection& c_;
    Clock clock_;
    bool clock_given_;
    PasswordCost cost_;
};

inline constexpr std::size_t kMaxUserNameLength = 32;

// Throws AccountRefused unless the name is 1 to kMaxUserNameLength of letters, digits, '.',
// '-', '_' (it goes on the command line and into the trail).
void checkUserName(const std::string& user_name);

}  // namespace exo::accounts
