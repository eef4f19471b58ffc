// `device home` and `device show`: commissioning a station's device with no patient attached
// (services/device/commissioning.h), its record kept per station (audited), and what the
// drives and the record say now.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/run_options.h"
#include "core/runtime/log_setup.h"
#include "db/commissioning_repository.h"
#include "db/station_name.h"
#include "hal/can_exo.h"
#include "services/accounts/permission_denied.h"
#include "services/device/commissioning.h"
#include "services/device/device_homing.h"
#include "services/records/device_records.h"
#include "services/session/session_backend.h"
#include "services/session/session_json.h"

namespace exo::cli {
namespace {

struct DeviceOptions {
    std::string backend;
    std::string drives_path;
    std::string joint;
    std::string db;
    std::string json_path;
    bool no_patient = false;
    std::vector<double> power_on_posture;
};

// Homing moves each joint to its end and the arm to rest: nobody may be in the device.
std::string confirmNoPatient(const DeviceOptions& o) {
    if (o.no_patient) return "--no-patient";
    if (isatty(STDIN_FILENO) == 0) {
        throw std::invalid_argument(
            "device home moves each joint to its limit switch and the arm to its rest posture: "
            "no patient may be in the device. Confirm it with --no-patient (or run it at a "
            "terminal, which asks)");
    }
    std::cout << "Homing moves each joint to its limit switch, then the arm to its rest "
                 "posture.\nIs the device empty, with no patient attached? Type yes: "
              << std::flush;
    std::string answer;
    std::getline(std::cin, answer);
    if (answer != "yes") throw std::runtime_error("not confirmed: nothing moved");
    return "prompt";
}

std::optional<int> jointOf(const std::string& name) {
    if (name.empty()) return std::nullopt;
    for (int j = 0; j < kJoints; ++j) {
        if (name == kJointNames[j]) return j;
    }
    throw std::invalid_argument(fmt::format("--joint {}: expected shoulder or elbow", name));
}

void printRecord(const services::CommissioningRecord& r) {
    for (const auto& joint : r.joints) {
        if (!joint) continue;
        const services::JointCommissioning& c = *joint;
        fmt::print(
            "{}: {} serial 0x{:08X}, firmware {:04X}; motor check {}, direction {}; homing {} "
            "{}{}\n",
            kJointNames[c.joint], c.identity.name.empty() ? "drive" : c.identity.name,
            c.identity.serial_number, c.identity.software_version,
            c.measured_direction > 0   ? "right"
            : c.measured_direction < 0 ? "REVERSED"
                                       : "-",
            c.direction, c.homing_method, c.homed ? "done" : "not done",
            c.homed ? fmt::format(", the index {:.2f} of a motor turn from the switch",
                                  c.switch_to_index_turns)
                    : "");
    }
    for (const std::string& w : r.warnings) fmt::print("warning: {}\n", w);
    if (r.moved_to_rest) {
        fmt::print("at rest: shoulder {:.3f} rad, elbow {:.3f} rad\n", r.rest_posture[0],
                   r.rest_posture[1]);
    }
    fmt::print("{}\n", r.ok ? "homed: sessions may start" : "NOT homed: " + r.outcome);
}

void runHome(const DeviceOptions& o) {
    setUpLogging(false);
    services::requireDriveBackend(o.backend);
    OpenedDatabase opened = openDatabaseAs(o.db);
    const std::string station = db::stationName();
    records::requireCommissioning(opened.database.connection(), opened.actor, station, o.backend);
    const std::string confirmation = confirmNoPatient(o);
    services::HomingRequest request;
    request.backend = o.backend;
    request.drives_path = o.drives_path;
    request.joint = jointOf(o.joint);
    if (!o.power_on_posture.empty())
        request.power_on_posture = Vec2(o.power_on_posture[0], o.power_on_posture[1]);
    CommandMailbox commands;
    const services::CommissioningRecord record = services::homeDevice(request, commands);
    printRecord(record);
    const std::int64_t id = records::recordCommissioning(opened.database.connection(), opened.actor,
                                                         station, o.backend, record, confirmation);
    fmt::print("commissioning record {} kept for station '{}' ({})\n", id, station, o.backend);
    if (!o.json_path.empty()) services::writeJsonFile(o.json_path, record.toJson());
    if (!record.ok) throw std::runtime_error(record.outcome);
}

void runShow(const DeviceOptions& o) {
    setUpLogging(false);
    OpenedDatabase opened = openDatabaseAs(o.db);
    const std::string station = db::stationName();
    nlohmann::json out;
    out["station"] = station;
    if (!o.backend.empty()) {
        services::requireDriveBackend(o.backend);
        const services::ResolvedRun run = services::deviceRun();
        hal::HardwareBackend backend =
            services::makeSessionBackend(o.backend, run, run.seed, o.drives_path);
        backend.can->setPurpose(hal::CanPurpose::Commissioning);
        backend.can->configure();
        HardwareReading reading;
        backend.can->read(reading);
        nlohmann::json drives = nlohmann::json::array();
        for (int j = 0; j < kJoints; ++j) {
            const auto& id = backend.can->identity(j);
            fmt::print("{}: node {}, {} serial 0x{:08X}, firmware {:04X}, hardware {:04X}: {}\n",
                       kJointNames[j], backend.can->config().joints[j].node_id, id.name,
                       id.serial_number, id.software_version, id.hardware_version,
                       reading.referenced[j] ? "homed since its power-on"
                                             : "NOT homed since its power-on");
            drives.push_back({{"joint", kJointNames[j]},
                              {"serial_number", id.serial_number},
                              {"homed", reading.referenced[j]}});
        }
        backend.can->deactivate();
        out["drives"] = drives;
    }
    db::CommissioningRepository records(opened.database.connection());
    const auto rows = records.list(station);
    nlohmann::json stored = nlohmann::json::array();
    if (rows.empty()) fmt::print("no commissioning record for station '{}'\n", station);
    for (const db::CommissioningRow& r : rows) {
        fmt::print("record {} ({}, {}): {}; serials 0x{:08X} / 0x{:08X}; no patient: {}\n", r.id,
                   r.backend, r.created_at, r.ok ? "homed" : r.outcome, r.shoulder_serial,
                   r.elbow_serial, r.no_patient_confirmed);
        stored.push_back({{"id", r.id},
                          {"backend", r.backend},
                          {"created_at", r.created_at},
                          {"ok", r.ok},
                          {"record", nlohmann::json::parse(r.record_json)}});
    }
    out["records"] = stored;
    if (!o.json_path.empty()) services::writeJsonFile(o.json_path, out);
}

}  // namespace

void addDeviceCommand(CLI::App& app) {
    auto o = std::make_shared<DeviceOptions>();
    CLI::App* device =
        app.add_subcommand("device", "the station's device: commissioning (homing) and its record");
    device->require_subcommand(1);
    CLI::App* home = device->add_subcommand(
        "home",
        "commission the device with no patient attached: each joint's motor check, the drive's "
        "homing and the direction against gravity, then the arm to its rest posture; once per "
        "drive power-on");
    home->add_option("--backend", o->backend, "can:IFACE (e.g. can:can0) or can-emulated")
        ->required();
    home->add_option("--joint", o->joint, "shoulder or elbow: that joint only");
    home->add_option("--drives", o->drives_path,
                     "FILE.yaml: the drives (default: resources/config/drives.yaml's values)");
    home->add_option("--json", o->json_path, "FILE: the commissioning record as JSON");
    home->add_flag("--no-patient", o->no_patient,
                   "confirm that no patient is in the device (a terminal is asked otherwise)");
    home->add_option("--power-on-posture", o->power_on_posture,
                     "can-emulated: SHOULDER ELBOW, rad, where the emulated arm is at power-on")
        ->expected(2);
    addDbOption(*home, o->db);
    home->callback([o] { runHome(*o); });
    CLI::App* show = device->add_subcommand(
        "show",
        "the drives (with --backend: their identity and whether they are homed) and this "
        "station's commissioning records");
    show->add_option("--backend", o->backend, "can:IFACE or can-emulated: ask the drives too");
    show->add_option("--drives", o->drives_path, "FILE.yaml: the drives");
    show->add_option("--json", o->json_path, "FILE: the same as JSON");
    addDbOption(*show, o->db);
    show->callback([o] { runShow(*o); });
}

}  // namespace exo::cli
