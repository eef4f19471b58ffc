#pragma once
// What this login may do for the real-time loop, read without changing anything: the
// scheduling priority it may take (CAP_SYS_NICE, or RLIMIT_RTPRIO, which the .deb's rule in
// /etc/security/limits.d grants the `exorehab` group, as JACK's audio group does) and the
// memory it may lock, and, when it may not, what to do about it.
#include <cstddef>
#include <cstdint>
#include <string>

namespace exo {

inline constexpr const char* kRealtimeGroup = "exorehab";
inline constexpr const char* kRealtimeLimitsFile = "/etc/security/limits.d/95-exorehab.conf";

// What to do when real-time scheduling is not in effect, as data (the GUI words it).
enum class RealtimeAdvice : std::uint8_t {
    None,              // granted
    InstallRule,       // no exorehab group on this machine: the package's rule is missing
    JoinGroup,         // the login is not in the group: add it, then log in again
    LogInAgain,        // added to the group after this login began
    LimitsNotApplied,  // in the group, but this login's PAM session did not apply limits.d
};

struct RealtimeGrant {
    bool cap_sys_nice = false;  // in the effective set (root, or a capability given)
    int rtprio_limit = 0;       // RLIMIT_RTPRIO, soft
    bool cap_ipc_lock = false;
    std::uint64_t memlock_limit = 0;  // bytes, RLIMIT_MEMLOCK, soft (UINT64_MAX: unlimited)
    std::string user;                 // the login's name
    bool group_exists = false;
    bool group_lists_user = false;  // /etc/group names the user
    bool process_in_group = false;  // this process carries the group (getgroups)
    RealtimeAdvice advice = RealtimeAdvice::None;

    // The highest SCHED_FIFO priority this process may ask for; 0: none.
    int maxPriority() const noexcept { return cap_sys_nice ? 99 : rtprio_limit; }
    bool mayLock(std::size_t bytes) const noexcept {
        return cap_ipc_lock || memlock_limit >= bytes;
    }
};

RealtimeGrant queryRealtimeGrant();

// The advice in English (logs, the CLI, the session's record); empty for None.
std::string realtimeAdviceText(const RealtimeGrant& grant);

}  // namespace exo
