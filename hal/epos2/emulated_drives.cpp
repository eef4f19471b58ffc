#include "hal/epos2/emulated_drives.h"

#include <stdexcept>

#include "hal/canopen/cob_id.h"

namespace exo::hal {
namespace {

EmulatedDevice deviceAt(const Vec2& posture) {
    EmulatedDevice d;
    d.power_on_posture = posture;
    return d;
}

}  // namespace

// Watches the SYNCs: as the master sends one, paces the emulated clock (timed network,
// own clock: no sooner than a period after the last SYNC); as it arrives (after the
// drives, which see it at its own time), advances an untimed network's own clock one
// period and sets the network bus-off when due.
class EmulatedDrives::SyncWatcher final : public CanResponder, public CanTransmitObserver {
  public:
    SyncWatcher(EmulatedDrives& drives, VirtualCanEndpoint& endpoint, double dt, ManualClock* own)
        : drives_(drives), endpoint_(endpoint), dt_(dt), own_(own) {}
    void arm(double at) noexcept {
        at_ = at;
        armed_ = true;
    }
    void onTransmit(int, const CanFrame& f) noexcept override {
        if (f.id != canopen::kSyncId || own_ == nullptr || !drives_.network_.timed()) return;
        if (sent_ > 0) own_->advanceTo(last_sent_ + dt_);
        last_sent_ = own_->now();
        ++sent_;
    }
    bool serviceOneFrame() noexcept override {
        CanFrame f;
        if (endpoint_.receive(f, 0.0) != CanStatus::Ok) return false;
        if (f.id != canopen::kSyncId) return true;
        const double now = static_cast<double>(syncs_++) * dt_;
        if (own_ != nullptr && !drives_.network_.timed()) own_->advance(dt_);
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
    ManualClock* own_;
    long syncs_ = 0;
    long sent_ = 0;
    double last_sent_ = 0.0;
    double at_ = 0.0;
    bool armed_ = false;
};

EmulatedDrives::EmulatedDrives(const PlantParams& plant, const SubjectSpec& subject, double dt,
                               std::uint64_t seed, const EmulatedDevice& device,
                               const DriveConfig& drives, ManualClock* clock)
    : clock_(clock != nullptr ? clock : &own_clock_),
      network_(*clock_, device.bitrate),
      plant_(plant, subject, dt, seed, device) {
    master_ = &network_.addEndpoint();
    for (int j = 0; j < kJoints; ++j) {
        VirtualCanEndpoint& endpoint = network_.addEndpoint();
        drives_[j] = std::make_unique<Epos2Emulator>(endpoint, drives.joints[j].node_id, j, plant_);
        // Untimed, a TPDO queued for later would wait for a frame that never comes.
        drives_[j]->setProcessingTime(network_.timed() ? device.processing_time_s : 0.0);
        network_.attachResponder(endpoint, *drives_[j]);
    }
    VirtualCanEndpoint& watcher = network_.addEndpoint();
    const CanFilter sync_only{canopen::kSyncId, 0x7FF};
    watcher.setFilters(&sync_only, 1);
    watcher_ =
        std::make_unique<SyncWatcher>(*this, watcher, dt, clock != nullptr ? nullptr : &own_clock_);
    network_.attachResponder(watcher, *watcher_);
    network_.setTransmitObserver(watcher_.get());
}

EmulatedDrives::EmulatedDrives(const PlantParams& plant, const SubjectSpec& subject, double dt,
                               std::uint64_t seed, const Vec2& power_on_posture,
                               const DriveConfig& drives, ManualClock* clock)
    : EmulatedDrives(plant, subject, dt, seed, deviceAt(power_on_posture), drives, clock) {}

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
