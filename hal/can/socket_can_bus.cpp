#include "hal/can/socket_can_bus.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace exo::hal {
namespace {

double seconds(const timespec& ts) noexcept {
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double clockNow(clockid_t clock) noexcept {
    timespec ts{};
    clock_gettime(clock, &ts);
    return seconds(ts);
}

timespec toTimespec(double duration) noexcept {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(duration);
    ts.tv_nsec = static_cast<long>((duration - static_cast<double>(ts.tv_sec)) * 1e9);
    return ts;
}

// Fills ifr_name; the name length was checked by the constructor.
ifreq interfaceRequest(const std::string& name) noexcept {
    ifreq request{};
    std::memcpy(request.ifr_name, name.c_str(), std::min(name.size(), sizeof request.ifr_name - 1));
    return request;
}

std::string describe(const std::string& name, const std::string& what, int error_number) {
    return "SocketCAN interface '" + name + "': " + what + ": " + std::strerror(error_number);
}

void setOption(int fd, int level, int option, const void* value, socklen_t size,
               const std::string& name, const char* what) {
    if (setsockopt(fd, level, option, value, size) != 0) {
        throw std::runtime_error(describe(name, what, errno));
    }
}

// Checks that `name` exists, is a CAN interface and is up; returns its index.
int checkInterface(int fd, const std::string& name) {
    ifreq request = interfaceRequest(name);
    if (ioctl(fd, SIOCGIFINDEX, &request) != 0) {
        if (errno == ENODEV) {
            throw std::runtime_error("no CAN interface '" + name +
                                     "' (create it, e.g. ip link add dev " + name +
                                     " type vcan, or use --backend can-emulated)");
        }
        throw std::runtime_error(describe(name, "cannot look the interface up", errno));
    }
    const int index = request.ifr_ifindex;
    request = interfaceRequest(name);
    if (ioctl(fd, SIOCGIFHWADDR, &request) == 0 && request.ifr_hwaddr.sa_family != ARPHRD_CAN) {
        throw std::runtime_error("interface '" + name + "' is not a CAN interface");
    }
    request = interfaceRequest(name);
    if (ioctl(fd, SIOCGIFFLAGS, &request) != 0) {
        throw std::runtime_error(describe(name, "cannot read the interface flags", errno));
    }
    if ((request.ifr_flags & IFF_UP) == 0) {
        throw std::runtime_error("CAN interface '" + name +
                                 "' is down; bring it up with: ip link set " + name + " up");
    }
    return index;
}

}  // namespace

CanErrorInfo decodeCanErrorFrame(const CanFrame& frame) noexcept {
    CanErrorInfo info;
    if (!frame.error) return info;
    const std::uint32_t cls = frame.id;
    const auto& d = frame.data;
    info.tx_timeout = (cls & CAN_ERR_TX_TIMEOUT) != 0;
    info.lost_arbitration = (cls & CAN_ERR_LOSTARB) != 0;
    info.controller_problem = (cls & CAN_ERR_CRTL) != 0;
    info.protocol_violation = (cls & CAN_ERR_PROT) != 0;
    info.transceiver_problem = (cls & CAN_ERR_TRX) != 0;
    info.no_ack = (cls & CAN_ERR_ACK) != 0;
    info.bus_off = (cls & CAN_ERR_BUSOFF) != 0;
    info.bus_error = (cls & CAN_ERR_BUSERROR) != 0;
    info.restarted = (cls & CAN_ERR_RESTARTED) != 0;
    if (info.controller_problem) {
        info.error_warning = (d[1] & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
        info.error_passive = (d[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
        info.rx_overflow = (d[1] & CAN_ERR_CRTL_RX_OVERFLOW) != 0;
        info.tx_overflow = (d[1] & CAN_ERR_CRTL_TX_OVERFLOW) != 0;
    }
    // Drivers fill the error counters in data[6..7] (flagged by CAN_ERR_CNT on newer kernels).
    info.tx_error_count = d[6];
    info.rx_error_count = d[7];
    return info;
}

void toSocketCanFrame(const CanFrame& frame, can_frame& out) noexcept {
    out = can_frame{};
    if (frame.error) {
        out.can_id = CAN_ERR_FLAG | (frame.id & CAN_ERR_MASK);
    } else if (frame.extended) {
        out.can_id = CAN_EFF_FLAG | (frame.id & CAN_EFF_MASK);
    } else {
        out.can_id = frame.id & CAN_SFF_MASK;
    }
    if (frame.rtr) out.can_id |= CAN_RTR_FLAG;
    out.len = std::min<std::uint8_t>(frame.dlc, CAN_MAX_DLEN);
    std::memcpy(out.data, frame.data.data(), CAN_MAX_DLEN);
}

CanFrame fromSocketCanFrame(const can_frame& in) noexcept {
    CanFrame frame;
    frame.error = (in.can_id & CAN_ERR_FLAG) != 0;
    frame.extended = !frame.error && (in.can_id & CAN_EFF_FLAG) != 0;
    frame.rtr = !frame.error && (in.can_id & CAN_RTR_FLAG) != 0;
    if (frame.error) {
        frame.id = in.can_id & CAN_ERR_MASK;
    } else {
        frame.id = in.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    }
    frame.dlc = std::min<std::uint8_t>(in.len, CAN_MAX_DLEN);
    std::memcpy(frame.data.data(), in.data, CAN_MAX_DLEN);
    return frame;
}

SocketCanBus::SocketCanBus(const std::string& interface_name) : interface_name_(interface_name) {
    if (interface_name.empty() || interface_name.size() >= IFNAMSIZ) {
        throw std::runtime_error("invalid CAN interface name '" + interface_name + "'");
    }
    fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd_ < 0) {
        const int error_number = errno;
        if (error_number == EAFNOSUPPORT || error_number == EPROTONOSUPPORT) {
            throw std::runtime_error(
                "SocketCAN interface '" + interface_name +
                "': this kernel has no SocketCAN support (modules can, can-raw); load them or "
                "use --backend can-emulated");
        }
        throw std::runtime_error(
            describe(interface_name, "cannot open a raw CAN socket", error_number));
    }
    try {
        if_index_ = checkInterface(fd_, interface_name);
        const can_err_mask_t all_errors = CAN_ERR_MASK;
        setOption(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &all_errors, sizeof all_errors,
                  interface_name, "cannot enable error frames");
        const int on = 1;
        setOption(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on, interface_name,
                  "cannot enable receive timestamps");
        setOption(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on, interface_name,
                  "cannot enable the receive-overflow counter");
        setFilters(nullptr, 0);
        sockaddr_can address{};
        address.can_family = AF_CAN;
        address.can_ifindex = if_index_;
        if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
            throw std::runtime_error(describe(interface_name, "cannot bind", errno));
        }
    } catch (...) {
        ::close(fd_);
        fd_ = -1;
        throw;
    }
}

SocketCanBus::~SocketCanBus() {
    if (fd_ >= 0) ::close(fd_);
}

void SocketCanBus::setFilters(const CanFilter* filters, int count) {
    if (count < 0 || count > kMaxFilters || (count > 0 && filters == nullptr)) {
        throw std::invalid_argument("SocketCAN: between 0 and 512 receive filters");
    }
    // Flags are left out of the mask: a filter matches the identifier bits only, standard
    // and extended alike, as CanFilter documents. Empty: one filter that accepts everything.
    std::vector<can_filter> raw(count == 0 ? 1 : static_cast<std::size_t>(count), can_filter{0, 0});
    for (int i = 0; i < count; ++i) {
        raw[i].can_id = filters[i].id & CAN_EFF_MASK;
        raw[i].can_mask = filters[i].mask & CAN_EFF_MASK;
    }
    setOption(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
              static_cast<socklen_t>(raw.size() * sizeof(can_filter)), interface_name_,
              "cannot set the receive filters");
}

CanStatus SocketCanBus::send(const CanFrame& frame) noexcept {
    if (fd_ < 0) return CanStatus::Closed;
    if (link_down_) {
        if (!linkUp()) return CanStatus::BusOff;
        link_down_ = false;  // the link came back: the controller was restarted with it
        bus_off_ = false;
    }
    if (bus_off_) return CanStatus::BusOff;  // a bus-off controller does not transmit
    can_frame raw;
    toSocketCanFrame(frame, raw);
    for (;;) {
        const ssize_t written = ::send(fd_, &raw, sizeof raw, MSG_DONTWAIT);
        if (written == static_cast<ssize_t>(sizeof raw)) {
            ++counters_.sent;
            return CanStatus::Ok;
        }
        if (written >= 0) {
            last_errno_ = EIO;
            return CanStatus::Error;
        }
        if (errno == EINTR) continue;
        if (errno == ENOBUFS || errno == EAGAIN) {  // the device queue is full: drop, don't wait
            ++counters_.send_would_block;
            return CanStatus::WouldBlock;
        }
        return noteError(errno);
    }
}

CanStatus SocketCanBus::receive(CanFrame& frame, double deadline) noexcept {
    if (fd_ < 0) return CanStatus::Closed;
    if (link_down_) {
        if (!linkUp()) return CanStatus::BusOff;
        link_down_ = false;
        bus_off_ = false;
    }
    for (;;) {
        const CanStatus status = readOne(frame);
        if (status != CanStatus::WouldBlock) return status;
        const double remaining = deadline - clockNow(CLOCK_MONOTONIC);
        if (remaining <= 0.0) return CanStatus::WouldBlock;
        pollfd descriptor{fd_, POLLIN, 0};
        const timespec timeout = toTimespec(remaining);
        if (ppoll(&descriptor, 1, &timeout, nullptr) < 0 && errno != EINTR) return noteError(errno);
        // POLLERR (e.g. ENETDOWN) is reported by the next recvmsg.
    }
}

CanStatus SocketCanBus::readOne(CanFrame& frame) noexcept {
    can_frame raw{};
    iovec buffer{&raw, sizeof raw};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
    msghdr message{};
    message.msg_iov = &buffer;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const ssize_t size = recvmsg(fd_, &message, MSG_DONTWAIT);
    if (size < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return CanStatus::WouldBlock;
        return noteError(errno);
    }
    // Read back to back: the offset between the clocks moves the kernel's CLOCK_REALTIME
    // stamp onto CLOCK_MONOTONIC.
    const double received_mono = clockNow(CLOCK_MONOTONIC);
    const double received_real = clockNow(CLOCK_REALTIME);
    if (size != static_cast<ssize_t>(sizeof raw)) {  // not a classic CAN frame: count, skip
        ++counters_.dropped;
        return CanStatus::WouldBlock;
    }
    double kernel_age = 0.0;  // how long the frame waited in the kernel before we read it
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
        if (c->cmsg_level != SOL_SOCKET) continue;
        if (c->cmsg_type == SCM_TIMESTAMPNS) {
            timespec stamp{};
            std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
            kernel_age = std::max(0.0, received_real - seconds(stamp));
        } else if (c->cmsg_type == SO_RXQ_OVFL) {
            std::uint32_t overflowed = 0;
            std::memcpy(&overflowed, CMSG_DATA(c), sizeof overflowed);
            if (overflowed > errors_.socket_rx_overflow) {
                counters_.dropped += overflowed - errors_.socket_rx_overflow;
                errors_.socket_rx_overflow = overflowed;
            }
        }
    }
    frame = fromSocketCanFrame(raw);
    // Frames come in kernel order: their stamps never go back, whatever the clock offset does.
    frame.timestamp = std::max(received_mono - kernel_age, last_timestamp_);
    last_timestamp_ = frame.timestamp;
    if (!frame.error) {
        ++counters_.received;
        return CanStatus::Ok;
    }
    ++counters_.error_frames;
    noteErrorFrame(frame);
    return decodeCanErrorFrame(frame).bus_off ? CanStatus::BusOff : CanStatus::Ok;
}

void SocketCanBus::noteErrorFrame(const CanFrame& frame) noexcept {
    const CanErrorInfo info = decodeCanErrorFrame(frame);
    if (info.bus_off) {
        ++errors_.bus_off;
        bus_off_ = true;
    }
    if (info.restarted) {
        ++errors_.restarted;
        bus_off_ = false;
    }
    errors_.error_passive += info.error_passive ? 1 : 0;
    errors_.error_warning += info.error_warning ? 1 : 0;
    errors_.protocol_violation += info.protocol_violation ? 1 : 0;
    errors_.no_ack += info.no_ack ? 1 : 0;
    errors_.lost_arbitration += info.lost_arbitration ? 1 : 0;
    errors_.tx_timeout += info.tx_timeout ? 1 : 0;
    errors_.bus_error += info.bus_error ? 1 : 0;
    errors_.controller_overflow += (info.rx_overflow || info.tx_overflow) ? 1 : 0;
}

CanStatus SocketCanBus::noteError(int error_number) noexcept {
    if (error_number == ENETDOWN || error_number == ENODEV) {  // taken down or removed
        if (!link_down_) ++errors_.interface_down;
        link_down_ = true;
        return CanStatus::BusOff;
    }
    last_errno_ = error_number;
    return CanStatus::Error;
}

bool SocketCanBus::linkUp() const noexcept {
    ifreq request = interfaceRequest(interface_name_);
    return ioctl(fd_, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP) != 0;
}

}  // namespace exo::hal
