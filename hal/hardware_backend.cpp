#include "hal/hardware_backend.h"

#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "hal/can/interface_lock.h"
#include "hal/can/socket_can_bus.h"
#include "hal/can_exo.h"
#include "hal/canopen/bus_budget.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/emulated_fault_injector.h"
#include "hal/simulated_exo.h"

namespace exo::hal {
namespace {

// The master's bus, optionally behind a recorder, and CanExo on it.
struct CanMaster {
    CanMaster(CanBus& bus, const HardwareBackendOptions& o, double dt, const std::string& name)
        : recorder(o.record_frames ? std::make_unique<RecordingCanBus>(bus, o.ring_capacity)
                                   : nullptr),
          exo(recorder ? static_cast<CanBus&>(*recorder) : bus, o.drives, dt, name) {}
    CanCounters counters() const noexcept {
        CanCounters c = exo.counters();
        if (recorder) c.queue_drops += recorder->ring().dropped();
        return c;
    }
    std::unique_ptr<RecordingCanBus> recorder;
    CanExo exo;
};

// Fills what both CAN backends share.
void exposeMaster(HardwareBackend& b, CanMaster& master) {
    b.hardware = &master.exo;
    b.can = &master.exo;
    if (master.recorder) b.frames = &master.recorder->ring();
    b.can_counters = [m = &master] { return m->counters(); };
}

struct EmulatedSetup {
    EmulatedSetup(const HardwareBackendOptions& o, const PlantParams& plant,
                  const SubjectSpec& subject, double dt, std::uint64_t seed)
        : drives(plant, subject, dt, seed, o.device, o.drives),
          injector(drives),
          master(drives.masterBus(), o, dt, "the virtual bus") {}
    EmulatedDrives drives;
    EmulatedFaultInjector injector;
    CanMaster master;
};

// The interface lock first: a second master on this machine is refused before it even
// opens the bus.
struct SocketSetup {
    SocketSetup(const std::string& iface, const HardwareBackendOptions& o, double dt)
        : lock(iface), bus(iface), master(bus, o, dt, iface) {}
    InterfaceLock lock;
    SocketCanBus bus;
    CanMaster master;
};

}  // namespace

HardwareBackend makeHardwareBackend(const HardwareBackendOptions& o, const PlantChoice& plant,
                                    double dt, std::uint64_t seed, const Vec2& start_position) {
    HardwareBackend b;
    if (o.name == "sim") {
        auto exo = std::make_shared<SimulatedExo>(plant, dt, seed, start_position);
        b.hardware = exo.get();
        b.owner = exo;
        return b;
    }
    const bool can = o.name == "can-emulated" || o.name.rfind("can:", 0) == 0;
    if (can && plant.kind != PlantKind::Exo) {
        throw std::invalid_argument(fmt::format(
            "--backend {}: the CAN backends drive the exoskeleton's two EPOS2 drives; use "
            "--plant exo (or --backend sim)",
            o.name));
    }
    // Before any bus is opened: the cycle must fit the bus (the emulated wire too).
    if (can) requireBusBudget(o.drives, dt);
    if (o.name == "can-emulated") {
        auto setup = std::make_shared<EmulatedSetup>(
            o, plant.params, o.without_subject ? parseSubject("exo") : plant.subject, dt, seed);
        b.attach_subject = [drives = &setup->drives](const SubjectSpec& s) {
            drives->attachSubject(s);
        };
        b.true_posture = [drives = &setup->drives] {
            return Vec2(drives->plant().simulator().position());
        };
        exposeMaster(b, setup->master);
        b.injector = &setup->injector;
        b.interface_name = o.drives.log_interface;
        b.owner = setup;
        return b;
    }
    if (o.name.rfind("can:", 0) == 0 && o.name.size() > 4) {
        const std::string iface = o.name.substr(4);
        auto setup = std::make_shared<SocketSetup>(iface, o, dt);
        exposeMaster(b, setup->master);
        b.interface_name = iface;
        b.owner = setup;
        return b;
    }
    throw std::invalid_argument(fmt::format(
        "unknown backend '{}': expected sim, can-emulated or can:IFACE (e.g. can:can0)", o.name));
}

}  // namespace exo::hal
