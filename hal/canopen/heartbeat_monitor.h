#pragma once
// Heartbeat consumer (CiA 301 object 0x1016 semantics) for a fixed set of nodes: a node
// is lost when no heartbeat arrived for its consumer timeout. Times are seconds on the
// bus's monotonic clock: a heartbeat's receive timestamp, the cycle's time. Real-time safe.
#include <array>
#include <cstdint>

namespace exo::hal::canopen {

template <int N>
class HeartbeatMonitor {
  public:
    // Starts (or restarts) watching: every node gets one timeout of grace from `now`.
    void start(const std::array<int, N>& nodes, double timeout_s, double now) noexcept {
        nodes_ = nodes;
        timeout_s_ = timeout_s;
        last_.fill(now);
        state_.fill(0xFF);
        running_ = true;
    }
    void stop() noexcept { running_ = false; }

    // Records a heartbeat; false when the node is not watched.
    bool onHeartbeat(int node, std::uint8_t nmt_state, double now) noexcept {
        for (int i = 0; i < N; ++i) {
            if (nodes_[i] != node) continue;
            last_[i] = now;
            state_[i] = nmt_state;
            return true;
        }
        return false;
    }

    // The index of the first node whose heartbeat is overdue at `now`, or -1.
    int expired(double now) const noexcept {
        if (!running_) return -1;
        for (int i = 0; i < N; ++i) {
            // A hair of tolerance: emulated times are sums of periods, not exact.
            if (now - last_[i] >= timeout_s_ - 1e-9) return i;
        }
        return -1;
    }
    double lastHeartbeat(int i) const noexcept { return last_[i]; }
    std::uint8_t lastState(int i) const noexcept { return state_[i]; }
    double timeout() const noexcept { return timeout_s_; }

  private:
    std::array<int, N> nodes_{};
    std::array<double, N> last_{};
    std::array<std::uint8_t, N> state_{};
    double timeout_s_ = 0.0;
    bool running_ = false;
};

}  // namespace exo::hal::canopen
