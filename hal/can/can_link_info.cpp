#include "hal/can/can_link_info.h"

// net/if.h before the kernel headers: it tells linux/if.h not to define IFF_* again.
#include <net/if.h>
// clang-format off
#include <linux/can/netlink.h>
#include <linux/if_arp.h>
#include <linux/if_link.h>
#include <linux/rtnetlink.h>
// clang-format on
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace exo::hal {
namespace {

const char* operState(unsigned state) {
    switch (state) {
        case IF_OPER_UP:
            return "up";
        case IF_OPER_DOWN:
            return "down";
        case IF_OPER_DORMANT:
            return "dormant";
        case IF_OPER_LOWERLAYERDOWN:
            return "lower layer down";
        case IF_OPER_NOTPRESENT:
            return "not present";
        case IF_OPER_TESTING:
            return "testing";
        default:
            return "unknown";
    }
}

const char* canState(std::uint32_t state) {
    switch (state) {
        case CAN_STATE_ERROR_ACTIVE:
            return "error-active";
        case CAN_STATE_ERROR_WARNING:
            return "error-warning";
        case CAN_STATE_ERROR_PASSIVE:
            return "error-passive";
        case CAN_STATE_BUS_OFF:
            return "bus-off";
        case CAN_STATE_STOPPED:
            return "stopped";
        case CAN_STATE_SLEEPING:
            return "sleeping";
        default:
            return "unknown";
    }
}

// IFLA_INFO_DATA of a "can" link: its bit timing and state.
void readCanData(const rtattr* data, CanLinkInfo& out) {
    int left = static_cast<int>(RTA_PAYLOAD(data));
    for (const rtattr* a = static_cast<const rtattr*>(RTA_DATA(data)); RTA_OK(a, left);
         a = RTA_NEXT(a, left)) {
        if (a->rta_type == IFLA_CAN_BITTIMING && RTA_PAYLOAD(a) >= sizeof(can_bittiming)) {
            can_bittiming timing{};
            std::memcpy(&timing, RTA_DATA(a), sizeof(timing));
            if (timing.bitrate > 0) out.bitrate = timing.bitrate;
        } else if (a->rta_type == IFLA_CAN_STATE && RTA_PAYLOAD(a) >= sizeof(std::uint32_t)) {
            std::uint32_t state = 0;
            std::memcpy(&state, RTA_DATA(a), sizeof(state));
            out.can_state = canState(state);
        }
    }
}

void readLinkInfo(const rtattr* info, CanLinkInfo& out) {
    int left = static_cast<int>(RTA_PAYLOAD(info));
    const rtattr* data = nullptr;
    for (const rtattr* a = static_cast<const rtattr*>(RTA_DATA(info)); RTA_OK(a, left);
         a = RTA_NEXT(a, left)) {
        if (a->rta_type == IFLA_INFO_KIND) {
            out.kind.assign(static_cast<const char*>(RTA_DATA(a)),
                            strnlen(static_cast<const char*>(RTA_DATA(a)), RTA_PAYLOAD(a)));
        } else if (a->rta_type == IFLA_INFO_DATA) {
            data = a;
        }
    }
    if (data != nullptr && out.kind == "can") readCanData(data, out);
}

void readLink(const nlmsghdr* h, CanLinkInfo& out) {
    const auto* ifi = static_cast<const ifinfomsg*>(NLMSG_DATA(h));
    out.is_can = ifi->ifi_type == ARPHRD_CAN;
    out.up = (ifi->ifi_flags & IFF_UP) != 0;
    int left = static_cast<int>(IFLA_PAYLOAD(h));
    for (const rtattr* a = IFLA_RTA(ifi); RTA_OK(a, left); a = RTA_NEXT(a, left)) {
        if (a->rta_type == IFLA_OPERSTATE && RTA_PAYLOAD(a) >= 1) {
            out.operstate = operState(*static_cast<const unsigned char*>(RTA_DATA(a)));
        } else if (a->rta_type == IFLA_LINKINFO) {
            readLinkInfo(a, out);
        }
    }
}

}  // namespace

CanLinkInfo readCanLink(const std::string& interface_name) {
    CanLinkInfo out;
    out.name = interface_name;
    const unsigned index = if_nametoindex(interface_name.c_str());
    if (index == 0) {
        out.error = "no such network interface";
        return out;
    }
    out.exists = true;
    const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
    if (fd < 0) {
        out.error = std::string("rtnetlink: ") + std::strerror(errno);
        return out;
    }
    struct {
        nlmsghdr header;
        ifinfomsg info;
    } request{};
    request.header.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
    request.header.nlmsg_type = RTM_GETLINK;
    request.header.nlmsg_flags = NLM_F_REQUEST;
    request.header.nlmsg_seq = 1;
    request.info.ifi_family = AF_UNSPEC;
    request.info.ifi_index = static_cast<int>(index);
    timeval timeout{1, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    if (send(fd, &request, request.header.nlmsg_len, 0) < 0) {
        out.error = std::string("rtnetlink: ") + std::strerror(errno);
        close(fd);
        return out;
    }
    alignas(nlmsghdr) std::array<char, 16384> buffer{};
    const ssize_t n = recv(fd, buffer.data(), buffer.size(), 0);
    close(fd);
    if (n <= 0) {
        out.error = std::string("rtnetlink: no answer: ") + std::strerror(errno);
        return out;
    }
    int left = static_cast<int>(n);
    for (const auto* h = reinterpret_cast<const nlmsghdr*>(buffer.data()); NLMSG_OK(h, left);
         h = NLMSG_NEXT(h, left)) {
        if (h->nlmsg_type == NLMSG_ERROR) {
            const auto* e = static_cast<const nlmsgerr*>(NLMSG_DATA(h));
            if (e->error != 0) out.error = std::string("rtnetlink: ") + std::strerror(-e->error);
            break;
        }
        if (h->nlmsg_type == RTM_NEWLINK) {
            readLink(h, out);
            break;
        }
    }
    return out;
}

}  // namespace exo::hal
