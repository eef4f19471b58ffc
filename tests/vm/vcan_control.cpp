#include "tests/vm/vcan_control.h"

#include <linux/netlink.h>
#include <linux/pkt_sched.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace exo::vmtest {
namespace {

[[noreturn]] void fail(const std::string& what, int error_number) {
    throw std::runtime_error(what + ": " + std::strerror(error_number));
}

class FileDescriptor {
  public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

  private:
    int fd_;
};

struct QdiscRequest {
    nlmsghdr header;
    tcmsg tc;
    char attributes[128];
};

void addAttribute(QdiscRequest& request, unsigned short type, const void* data, std::size_t size) {
    auto* attribute = reinterpret_cast<rtattr*>(reinterpret_cast<char*>(&request) +
                                                NLMSG_ALIGN(request.header.nlmsg_len));
    attribute->rta_type = type;
    attribute->rta_len = static_cast<unsigned short>(RTA_LENGTH(size));
    std::memcpy(RTA_DATA(attribute), data, size);
    request.header.nlmsg_len =
        NLMSG_ALIGN(request.header.nlmsg_len) + RTA_ALIGN(attribute->rta_len);
}

// Sends one rtnetlink request and waits for its acknowledgement.
void transact(QdiscRequest& request, const std::string& what) {
    FileDescriptor fd(socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE));
    if (fd.get() < 0) fail(what + ": netlink socket", errno);
    request.header.nlmsg_flags |= NLM_F_REQUEST | NLM_F_ACK;
    request.header.nlmsg_seq = 1;
    if (send(fd.get(), &request, request.header.nlmsg_len, 0) < 0) fail(what, errno);
    char reply[1024];
    const ssize_t size = recv(fd.get(), reply, sizeof reply, 0);
    if (size < 0) fail(what, errno);
    const auto* header = reinterpret_cast<const nlmsghdr*>(reply);
    if (!NLMSG_OK(header, static_cast<unsigned>(size)) || header->nlmsg_type != NLMSG_ERROR) {
        throw std::runtime_error(what + ": unexpected netlink reply");
    }
    const auto* error = static_cast<const nlmsgerr*>(NLMSG_DATA(header));
    if (error->error != 0) fail(what, -error->error);
}

QdiscRequest rootQdiscRequest(const std::string& interface_name, unsigned short type) {
    QdiscRequest request{};
    request.header.nlmsg_len = NLMSG_LENGTH(sizeof(tcmsg));
    request.header.nlmsg_type = type;
    request.tc.tcm_family = AF_UNSPEC;
    request.tc.tcm_ifindex = static_cast<int>(if_nametoindex(interface_name.c_str()));
    request.tc.tcm_parent = TC_H_ROOT;
    if (request.tc.tcm_ifindex == 0) fail("no interface " + interface_name, errno);
    return request;
}

}  // namespace

void setLinkUp(const std::string& interface_name, bool up) {
    FileDescriptor fd(socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    ifreq request{};
    std::strncpy(request.ifr_name, interface_name.c_str(), IFNAMSIZ - 1);
    if (ioctl(fd.get(), SIOCGIFFLAGS, &request) != 0) fail("SIOCGIFFLAGS " + interface_name, errno);
    request.ifr_flags =
        static_cast<short>(up ? (request.ifr_flags | IFF_UP) : (request.ifr_flags & ~IFF_UP));
    if (ioctl(fd.get(), SIOCSIFFLAGS, &request) != 0) fail("SIOCSIFFLAGS " + interface_name, errno);
}

void addPlugQdisc(const std::string& interface_name, std::uint32_t limit_bytes) {
    QdiscRequest request = rootQdiscRequest(interface_name, RTM_NEWQDISC);
    request.header.nlmsg_flags = NLM_F_CREATE | NLM_F_EXCL;
    request.tc.tcm_handle = 0x10000;  // 1:
    addAttribute(request, TCA_KIND, "plug", 5);
    tc_plug_qopt options{};
    options.action = TCQ_PLUG_BUFFER;
    options.limit = limit_bytes;
    addAttribute(request, TCA_OPTIONS, &options, sizeof options);
    transact(request, "add plug qdisc on " + interface_name);
}

void deleteRootQdisc(const std::string& interface_name) {
    QdiscRequest request = rootQdiscRequest(interface_name, RTM_DELQDISC);
    transact(request, "delete root qdisc on " + interface_name);
}

}  // namespace exo::vmtest
