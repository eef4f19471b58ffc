#pragma once
// A CAN node for tests: answers each received frame with the next scripted response
// and keeps everything it received, so that tests compare against hand-computed frames.
#include <deque>
#include <vector>

#include "hal/can/virtual_can_bus.h"

namespace exo::hal::test {

inline CanFrame frameOf(std::uint32_t id, std::vector<std::uint8_t> bytes) {
    CanFrame f;
    f.id = id;
    f.dlc = static_cast<std::uint8_t>(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
    return f;
}

// The bytes of a frame, for readable comparisons.
inline std::vector<std::uint8_t> bytesOf(const CanFrame& f) {
    return {f.data.begin(), f.data.begin() + f.dlc};
}

class ScriptedPeer final : public CanResponder {
  public:
    ScriptedPeer(VirtualCanNetwork& network) : bus_(network.addEndpoint()) {
        network.attachResponder(bus_, *this);
    }
    bool serviceOneFrame() noexcept override {
        CanFrame f;
        if (bus_.receive(f, 0.0) != CanStatus::Ok) return false;
        received.push_back(f);
        if (!responses.empty()) {
            bus_.send(responses.front());
            responses.pop_front();
        }
        return true;
    }
    std::deque<CanFrame> responses;
    std::vector<CanFrame> received;

  private:
    VirtualCanEndpoint& bus_;
};

}  // namespace exo::hal::test
