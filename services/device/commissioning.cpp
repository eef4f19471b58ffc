#include "services/device/commissioning.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/config/controller_factory.h"
#include "core/model/arm_dynamics.h"
#include "core/runtime/device_loop.h"
#include "core/runtime/direction_probe.h"
#include "core/runtime/gravity_check.h"
#include "hal/can_exo.h"
#include "services/session/session_control.h"
#include "services/session/session_service.h"

namespace exo::services {
namespace {

// Cycles until the drive says its homing is attained (it moves by itself meanwhile).
class HomingWait final : public DeviceProcedure {
  public:
    explicit HomingWait(const hal::CanExo& can) : can_(can) {}
    bool step(const HardwareReading&, double, Vec2& torque) noexcept override {
        torque.setZero();
        return can_.homing().stage != hal::CanExo::HomingProgress::Stage::Attained;
    }

  private:
    const hal::CanExo& can_;
};

constexpr double kAmbiguousTurn = 0.1;  // of a motor turn: the index this close to the switch

std::string failureText(const DeviceRunResult& r) { return r.event.message.data(); }

// The direction check of one joint: the other on its brake.
bool checkDirection(hal::CanExo& can, int joint, double dt, const CommissioningOptions& o,
                    CommandMailbox& commands, JointCommissioning& out, CommissioningRecord& rec) {
    can.configure();
    std::array<bool, kJoints> in_use{};
    in_use[joint] = true;
    can.setJointsInUse(in_use);
    can.activate();
    DirectionProbe probe(joint, DirectionProbeSettings{}, dt);
    DeviceLimits limits;
    limits.travel = 0.2;
    limits.timeout = 2.0;
    DeviceLoop loop(can, commands, dt, o.realtime, limits);
    const DeviceRunResult r = loop.run(probe);
    out.measured_direction = probe.measuredSign();
    out.direction_response = probe.response();
    if (!r.ok) {
        rec.outcome =
            fmt::format("the {}'s direction check stopped: {}", kJointNames[joint], failureText(r));
        return false;
    }
    if (out.measured_direction < 0) {
        rec.outcome = fmt::format(
            "the {}'s motor turns against its own encoder: a torque moved the joint the other way "
            "than the encoder counts (response {:.2f} per kg m^2), and every session would push it "
            "the wrong way. Its two motor leads are swapped at the drive: swap them back, then "
            "commission again; no session may run before",
            kJointNames[joint], out.direction_response);
        return false;
    }
    return true;
}

// At the home posture (known now), the joint let go for a moment: gravity must move it the way
// the device's model says, as the master counts it.
bool checkGravity(hal::CanExo& can, const ResolvedRun& device, int joint, double dt,
                  const CommissioningOptions& o, CommandMailbox& commands, JointCommissioning& out,
                  CommissioningRecord& rec) {
    Vec2 home;
    for (int j = 0; j < kJoints; ++j) home[j] = can.config().joints[j].home_angle;
    const ArmDynamics model = ArmDynamics::exoAlone(device.plant.params, device.plant.subject);
    Vec2 free_joint = Vec2::Zero();
    free_joint[joint] = 1.0;
    // The free joint's acceleration under gravity alone, the other held by its brake.
    const double accel = -model.potentialTorque(home)[joint] / model.inertia(home)(joint, joint);
    if (std::fabs(accel) < 0.5) {
        rec.warnings.push_back(fmt::format(
            "the {}'s direction could not be checked against gravity at its home ({:.2f} rad): "
            "too little gravity there ({:.2f} rad/s^2); check it by hand before the first "
            "session",
            kJointNames[joint], home[joint], accel));
        return true;
    }
    can.configure();
    std::array<bool, kJoints> in_use{};
    in_use[joint] = true;
    can.setJointsInUse(in_use);
    can.activate();
    GravityCheck check(joint, accel > 0.0 ? 1 : -1, GravityCheckSettings{});
    DeviceLimits limits;
    limits.travel = 0.1;
    limits.timeout = 2.0;
    DeviceLoop loop(can, commands, dt, o.realtime, limits);
    const DeviceRunResult r = loop.run(check);
    out.gravity_motion_rad = check.motion();
    if (!r.ok) {
        rec.outcome =
            fmt::format("the {}'s gravity check stopped: {}", kJointNames[joint], failureText(r));
        return false;
    }
    if (check.agreement() < 0) {
        rec.outcome = fmt::format(
            "the {} fell the other way than gravity pulls it, as the master counts it ({:+.4f} rad "
            "where the model says {}): its motor is mounted the other way round than drives.yaml's "
            "direction ({}) says. Set drives.{}.direction: {} (with the homing_method and "
            "home_angle for that direction) and commission again; no session may run before",
            kJointNames[joint], check.motion(), accel > 0.0 ? "up" : "down", out.direction,
            kJointNames[joint], -out.direction);
        out.measured_direction = -1;
        return false;
    }
    if (check.agreement() == 0) {
        rec.warnings.push_back(fmt::format(
            "the {} did not move under gravity at its home: its direction was not checked "
            "(friction, or the other joint's brake): check it by hand",
            kJointNames[joint]));
    }
    return true;
}

bool home(hal::CanExo& can, int joint, double dt, const CommissioningOptions& o,
          CommandMailbox& commands, JointCommissioning& out, CommissioningRecord& rec) {
    const hal::DriveJointConfig& d = can.config().joints[joint];
    can.configure();
    can.prepareHoming(joint);
    can.activate();
    HomingWait wait(can);
    DeviceLimits limits;
    limits.velocity = 1.5 * d.homing_switch_speed + 0.2;
    limits.travel = (d.position_max - d.position_min) + 0.6;
    limits.timeout = d.homing_timeout_s + 1.0;
    DeviceLoop loop(can, commands, dt, o.realtime, limits);
    const DeviceRunResult r = loop.run(wait);
    const hal::CanExo::HomingProgress progress = can.homing();
    try {
        can.finishHoming();
    } catch (const std::exception& e) {
        if (r.ok) {
            rec.outcome = e.what();
            return false;
        }
    }
    if (!r.ok) {
        rec.outcome =
            fmt::format("the {}'s homing stopped: {}", kJointNames[joint], failureText(r));
        return false;
    }
    out.homed = true;
    out.homing_time_s = r.duration;
    if (progress.have_reference) {
        const double counts =
            std::fabs(static_cast<double>(progress.index_counts) - progress.reference_counts);
        out.switch_to_index_rad = counts / d.countsPerRadian();
        out.switch_to_index_turns = counts / d.encoder_counts_per_motor_rev;
        const double fraction = out.switch_to_index_turns - std::floor(out.switch_to_index_turns);
        if (fraction < kAmbiguousTurn || fraction > 1.0 - kAmbiguousTurn) {
            rec.warnings.push_back(fmt::format(
                "the {}'s index is {:.2f} of a motor turn from where the drive turned back: a "
                "switch that triggers a little early or late would home on the next index (a "
                "motor turn, {:.3f} rad, away). Turn the switch's cam or the motor's coupling",
                kJointNames[joint], fraction, 2.0 * std::numbers::pi / d.gear_ratio));
        }
    }
    return true;
}

// The rest posture by a short session of the device's own model-based controller.
bool moveToRest(hal::HardwareBackend& backend, const ResolvedRun& device,
                const CommissioningOptions& o, CommissioningRecord& rec) {
    ResolvedRun rest = device;
    rest.exercise = Exercise{};
    rest.exercise.name = "rest";
    rest.exercise.start_position = paperProtocol().start_position;
    for (int j = 0; j < kJoints; ++j)
        rest.exercise.joints[j].A = (*rest.exercise.start_position)[j];
    rest.exercise.duration = 0.5;
    rest.duration = 0.5;
    rest.config.controller_kind = "pd";
    rest.config.pd.gravity_model = ModelEstimate::Plant;  // the device alone: no patient
    rest.approach = true;
    // No patient: the device's own range, down to where its homes are (by its limit
    // switches, outside the range a patient's session may use).
    const hal::DriveConfig& drives = backend.can->config();
    for (int j = 0; j < kJoints; ++j) {
        const hal::DriveJointConfig& d = drives.joints[j];
        rest.range_of_motion[j].position_min = std::min(d.position_min, d.home_angle - 0.05);
        rest.range_of_motion[j].position_max = std::max(d.position_max, d.home_angle + 0.05);
    }
    auto controller = makeController(rest.config, rest.plant);
    SessionOptions options;
    options.command = "device home";
    options.backend = rec.backend;
    options.realtime = o.realtime;
    options.station_backend = std::make_shared<hal::HardwareBackend>(backend);
    SessionControl control;
    try {
        const SessionReport r = runSession(rest, *controller, options, control);
        if (r.loop.final_state != SessionState::Completed) {
            rec.outcome = "the move to the rest posture stopped: " + r.end_reason;
            return false;
        }
    } catch (const std::exception& e) {
        rec.outcome = std::string("the move to the rest posture could not start: ") + e.what();
        return false;
    }
    HardwareReading reading;
    backend.hardware->read(reading);
    rec.rest_posture = reading.q;
    rec.moved_to_rest = true;
    return true;
}

}  // namespace

nlohmann::json CommissioningRecord::toJson() const {
    nlohmann::json j;
    j["backend"] = backend;
    j["ok"] = ok;
    j["outcome"] = outcome;
    j["moved_to_rest"] = moved_to_rest;
    j["rest_posture_rad"] = {rest_posture[0], rest_posture[1]};
    j["warnings"] = warnings;
    nlohmann::json drives = nlohmann::json::array();
    for (const auto& joint : joints) {
        if (!joint) continue;
        const JointCommissioning& c = *joint;
        drives.push_back({
            {"joint", kJointNames[c.joint]},
            {"name", c.identity.name},
            {"vendor_id", c.identity.vendor_id},
            {"product_code", c.identity.product_code},
            {"revision", c.identity.revision},
            {"serial_number", c.identity.serial_number},
            {"software_version", fmt::format("{:04X}", c.identity.software_version)},
            {"hardware_version", fmt::format("{:04X}", c.identity.hardware_version)},
            {"direction", c.direction},
            {"measured_direction", c.measured_direction},
            {"direction_response", c.direction_response},
            {"gravity_motion_rad", c.gravity_motion_rad},
            {"homing_method", c.homing_method},
            {"homed", c.homed},
            {"homing_time_s", c.homing_time_s},
            {"switch_to_index_rad", c.switch_to_index_rad},
            {"switch_to_index_turns", c.switch_to_index_turns},
            {"home_angle", c.home_angle},
            {"continuous_current_ma", c.parameters.continuous_current_ma},
            {"output_current_ma", c.parameters.output_current_ma},
            {"max_following_error", c.parameters.max_following_error},
            {"quick_stop_option", c.parameters.quick_stop_option},
            {"software_limit_min", c.parameters.software_limit_min},
            {"software_limit_max", c.parameters.software_limit_max},
            {"home_offset", c.parameters.home_offset},
        });
    }
    j["drives"] = drives;
    return j;
}

CommissioningRecord commissionDevice(hal::HardwareBackend& backend, const ResolvedRun& device,
                                     const CommissioningOptions& o, CommandMailbox& commands) {
    if (backend.can == nullptr) {
        throw std::invalid_argument(
            "homing and the direction check are for the CAN drives: --backend can-emulated or "
            "can:IFACE");
    }
    hal::CanExo& can = *backend.can;
    const double dt = device.config.period;
    CommissioningRecord rec;
    rec.backend = backend.interface_name;
    can.setPurpose(hal::CanPurpose::Commissioning);
    for (int j = 0; j < kJoints; ++j) {
        if (o.joint && *o.joint != j) continue;
        JointCommissioning& out = rec.joints[j].emplace();
        const hal::DriveJointConfig& d = can.config().joints[j];
        out.joint = j;
        out.direction = d.direction;
        out.home_angle = d.home_angle;
        out.homing_method = hal::homingMethodName(d.homing_method);
        try {
            spdlog::info("commissioning: the {}'s direction check", kJointNames[j]);
            if (!checkDirection(can, j, dt, o, commands, out, rec)) break;
            out.identity = can.identity(j);
            spdlog::info("commissioning: homing the {} ({})", kJointNames[j], out.homing_method);
            if (!home(can, j, dt, o, commands, out, rec)) break;
            spdlog::info("commissioning: the {}'s direction against gravity", kJointNames[j]);
            if (!checkGravity(can, device, j, dt, o, commands, out, rec)) break;
        } catch (const std::exception& e) {
            rec.outcome =
                fmt::format("the {}'s commissioning failed: {}", kJointNames[j], e.what());
            break;
        }
    }
    can.setPurpose(hal::CanPurpose::Session);
    if (!rec.outcome.empty()) return rec;
    try {
        can.configure();  // the parameters as a session writes them, homed
        for (auto& joint : rec.joints) {
            if (joint) joint->parameters = can.parameters(joint->joint);
        }
    } catch (const std::exception& e) {
        rec.outcome = std::string("after homing the drives could not be set up: ") + e.what();
        return rec;
    }
    if (o.move_to_rest && !o.joint && !moveToRest(backend, device, o, rec)) return rec;
    rec.ok = true;
    rec.outcome = "homed";
    return rec;
}

}  // namespace exo::services
