#include "core/runtime/realtime_grant.h"

#include <grp.h>
#include <linux/capability.h>
#include <pwd.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace exo {
namespace {

bool hasCapability(int capability) {
    __user_cap_header_struct header{};
    header.version = _LINUX_CAPABILITY_VERSION_3;
    header.pid = 0;
    __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3]{};
    if (syscall(SYS_capget, &header, data) != 0) return false;
    return (data[capability / 32].effective & (1u << (capability % 32))) != 0;
}

std::uint64_t softLimit(int resource) {
    rlimit r{};
    if (getrlimit(resource, &r) != 0) return 0;
    if (r.rlim_cur == RLIM_INFINITY) return std::numeric_limits<std::uint64_t>::max();
    return static_cast<std::uint64_t>(r.rlim_cur);
}

std::string loginName() {
    if (const passwd* pw = getpwuid(getuid()); pw != nullptr) return pw->pw_name;
    return fmt::format("uid {}", getuid());
}

bool processHasGroup(gid_t gid) {
    if (getegid() == gid) return true;
    const int n = getgroups(0, nullptr);
    if (n <= 0) return false;
    std::vector<gid_t> groups(static_cast<std::size_t>(n));
    const int got = getgroups(n, groups.data());
    for (int i = 0; i < got; ++i) {
        if (groups[static_cast<std::size_t>(i)] == gid) return true;
    }
    return false;
}

}  // namespace

RealtimeGrant queryRealtimeGrant() {
    RealtimeGrant g;
    g.cap_sys_nice = hasCapability(CAP_SYS_NICE);
    g.cap_ipc_lock = hasCapability(CAP_IPC_LOCK);
    const std::uint64_t rtprio = softLimit(RLIMIT_RTPRIO);
    g.rtprio_limit = static_cast<int>(std::min<std::uint64_t>(rtprio, 99));
    g.memlock_limit = softLimit(RLIMIT_MEMLOCK);
    g.user = loginName();
    if (const group* gr = getgrnam(kRealtimeGroup); gr != nullptr) {
        g.group_exists = true;
        g.process_in_group = processHasGroup(gr->gr_gid);
        for (char** member = gr->gr_mem; member != nullptr && *member != nullptr; ++member) {
            if (g.user == *member) g.group_lists_user = true;
        }
        if (const passwd* pw = getpwuid(getuid()); pw != nullptr && pw->pw_gid == gr->gr_gid)
            g.group_lists_user = true;
    }
    if (g.maxPriority() > 0) {
        g.advice = RealtimeAdvice::None;
    } else if (!g.group_exists) {
        g.advice = RealtimeAdvice::InstallRule;
    } else if (g.process_in_group) {
        g.advice = RealtimeAdvice::LimitsNotApplied;
    } else if (g.group_lists_user) {
        g.advice = RealtimeAdvice::LogInAgain;
    } else {
        g.advice = RealtimeAdvice::JoinGroup;
    }
    return g;
}

std::string realtimeAdviceText(const RealtimeGrant& g) {
    switch (g.advice) {
        case RealtimeAdvice::None:
            return {};
        case RealtimeAdvice::InstallRule:
            return fmt::format(
                "this machine has no '{}' group and no real-time rule ({}): install the "
                "exorehab package (it adds both), then add the user to the group",
                kRealtimeGroup, kRealtimeLimitsFile);
        case RealtimeAdvice::JoinGroup:
            return fmt::format(
                "the user '{}' may not use real-time scheduling: add them to the '{}' group "
                "(sudo adduser {} {}), then log out and in again",
                g.user, kRealtimeGroup, g.user, kRealtimeGroup);
        case RealtimeAdvice::LogInAgain:
            return fmt::format(
                "the user '{}' was added to the '{}' group after this login began: log out and "
                "in again",
                g.user, kRealtimeGroup);
        case RealtimeAdvice::LimitsNotApplied:
            return fmt::format(
                "the user '{}' is in the '{}' group but this login did not apply {} (its PAM "
                "session has no pam_limits): start ExoRehab from the desktop's own login, or add "
                "'session required pam_limits.so' to that login's PAM file",
                g.user, kRealtimeGroup, kRealtimeLimitsFile);
    }
    return {};
}

}  // namespace exo
