#include "hal/epos2/emulated_drives.h"

#include <stdexcept>

#include "hal/canopen/cob_id.h"

namespace exo::hal {

// Watches the SYNCs on its own endpoint: advances the emulated clock one period per
// SYNC (after the drives have handled it: they see the SYNC at its own time) and sets
// the network bus-off when due.
class EmulatedDrives::SyncWatcher final : public CanResponder {
  public:
    SyncWatcher(EmulatedDrives& drives, VirtualCanEndpoint& endpoint, double dt,
                ManualClock* advanced)
        : drives_(drives), endpoint_(endpoint), dt_(dt), advanced_(advanced) {}
    void arm(double at) noexcept {
        at_ = at;
        armed_ = true;
    }
    bool serviceOneFrame() noexcept override {
        CanFrame f;
        if (endpoint_.receive(f, 0.0) != CanStatus::Ok) return false;
        if (f.id != canopen::kSyncId) return true;
        const double now = static_cast<double>(syncs_++) * dt_;
        if (advanced_ != nullptr) advanced_->advance(dt_);
        if (armed_ && now >= at_ - 1e-9) {
            armed_ = false;
            drives_.inject(EmulatedFault::BusOff);
        }
        return true;
    }

  private:
    EmulatedDrives& drives_;
    VirtualCanEndpoint& endpoint_;
    double dt_;
    ManualClock* advanced_;
    long syncs_ = 0;
    double at_ = 0.0;
    bool armed_ = false;
};

EmulatedDrives::EmulatedDrives(const PlantParams& plant, const SubjectSpec& subject, double dt,
                               std::uint64_t seed, const Vec2& initial_position,
                               const DriveConfig& drives, ManualClock* clock)
    : clock_(clock != nullptr ? clock : &own_clock_),
      network_(*clock_),
      plant_(plant, subject, dt, seed, initial_position) {
    master_ = &network_.addEndpoint();
    for (int j = 0; j < kJoints; ++j) {
        VirtualCanEndpoint& endpoint = network_.addEndpoint();
        drives_[j] = std::make_unique<Epos2Emulator>(endpoint, drives.joints[j].node_id, j, plant_);
        network_.attachResponder(endpoint, *drives_[j]);
    }
    VirtualCanEndpoint& watcher = network_.addEndpoint();
    const CanFilter sync_only{canopen::kSyncId, 0x7FF};
    watcher.setFilters(&sync_only, 1);
    watcher_ =
        std::make_unique<SyncWatcher>(*this, watcher, dt, clock != nullptr ? nullptr : &own_clock_);
    network_.attachResponder(watcher, *watcher_);
}

EmulatedDrives::~EmulatedDrives() = default;

void EmulatedDrives::inject(EmulatedFault fault, int joint) noexcept {
    if (fault == EmulatedFault::BusOff) {
        network_.setBusOff(true);
        for (auto& drive : drives_) drive->onBusOff();
    } else {
        drives_[joint]->inject(fault);
    }
}

void EmulatedDrives::schedule(EmulatedFault fault, double at, int joint) {
    if (joint < 0 || joint >= kJoints)
        throw std::invalid_argument("fault injection: no such joint");
    if (fault == EmulatedFault::BusOff) {
        watcher_->arm(at);
    } else if (!drives_[joint]->schedule(fault, at)) {
        throw std::invalid_argument("fault injection: at most 8 scheduled faults per drive");
    }
}

}  // namespace exo::hal
