#pragma once
// Interface control for the VM guest test (root inside the guest): link up/down through
// SIOCSIFFLAGS, and a "plug" root qdisc through rtnetlink, which holds every frame queued
// as a CAN controller with full transmit mailboxes does, so that the queue fills (ENOBUFS).
#include <cstdint>
#include <string>

namespace exo::vmtest {

void setLinkUp(const std::string& interface_name, bool up);
// A plug qdisc that buffers at most `limit_bytes` (a CAN frame is 16 bytes) and sends nothing.
void addPlugQdisc(const std::string& interface_name, std::uint32_t limit_bytes);
// Removes the root qdisc (the queued frames are dropped); the interface gets its default back.
void deleteRootQdisc(const std::string& interface_name);

}  // namespace exo::vmtest
