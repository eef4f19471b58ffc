#include "hal/epos2/drive_config.h"

#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo::hal {

double DriveJointConfig::countsPerRadian() const {
    return encoder_counts_per_motor_rev * gear_ratio / (2.0 * std::numbers::pi);
}

double DriveJointConfig::rpmPerRadPerSecond() const {
    return gear_ratio * 60.0 / (2.0 * std::numbers::pi);
}

DriveConfig driveConfigFor(const PlantParams& plant) {
    DriveConfig c{};
    for (int j = 0; j < kJoints; ++j) {
        DriveJointConfig& d = c.joints[j];
        const JointActuator& a = plant.actuators[j];
        d.node_id = j + 1;
        d.gear_ratio = a.gear_ratio;
        d.torque_constant = a.torque_constant;
        d.efficiency = a.efficiency;
        d.current_limit = a.current_limit;
        d.encoder_counts_per_motor_rev = plant.sensor.encoder_counts_per_motor_rev;
    }
    return c;
}

void DriveConfig::validate() const {
    auto positive = [](double v, const std::string& name) {
        if (!(v > 0.0))
            throw std::invalid_argument(fmt::format("{} must be positive (got {})", name, v));
    };
    for (int j = 0; j < kJoints; ++j) {
        const DriveJointConfig& d = joints[j];
        const std::string key = fmt::format("drives.{}", kJointNames[j]);
        if (d.node_id < 1 || d.node_id > 127) {
            throw std::invalid_argument(
                fmt::format("{}.node_id must be 1..127 (got {})", key, d.node_id));
        }
        positive(d.gear_ratio, key + ".gear_ratio");
        positive(d.encoder_counts_per_motor_rev, key + ".encoder_counts_per_motor_rev");
        positive(d.torque_constant, key + ".torque_constant");
        positive(d.efficiency, key + ".efficiency");
        positive(d.current_limit, key + ".current_limit");
        positive(d.max_position_step, key + ".max_position_step");
        if (d.current_limit > 32.767) {
            throw std::invalid_argument(fmt::format(
                "{}.current_limit must fit 0x2030 (INT16 mA): at most 32.767 A (got {})", key,
                d.current_limit));
        }
    }
    if (joints[0].node_id == joints[1].node_id) {
        throw std::invalid_argument("drives.shoulder.node_id and drives.elbow.node_id must differ");
    }
    if (heartbeat_producer_ms < 1 || heartbeat_consumer_timeout_ms <= heartbeat_producer_ms) {
        throw std::invalid_argument(fmt::format(
            "drives.heartbeat_consumer_timeout_ms ({}) must exceed heartbeat_producer_ms ({}) >= 1",
            heartbeat_consumer_timeout_ms, heartbeat_producer_ms));
    }
    if (master_node_id < 1 || master_node_id > 127 || master_node_id == joints[0].node_id ||
        master_node_id == joints[1].node_id) {
        throw std::invalid_argument(fmt::format(
            "drives.master_node_id must be 1..127 and differ from the drives' node ids {} and {} "
            "(got {})",
            joints[0].node_id, joints[1].node_id, master_node_id));
    }
    // 0x1016's timeout is 16 bits of ms; 0 would switch the drives' watch of the master off.
    if (master_heartbeat_ms < 1 || master_heartbeat_timeout_ms <= master_heartbeat_ms ||
        master_heartbeat_timeout_ms > 65535) {
        throw std::invalid_argument(fmt::format(
            "drives.master_heartbeat_timeout_ms ({}) must exceed master_heartbeat_ms ({}) >= 1 "
            "and be at most 65535",
            master_heartbeat_timeout_ms, master_heartbeat_ms));
    }
    if (missing_tpdo_cycles < 1)
        throw std::invalid_argument("drives.missing_tpdo_cycles must be >= 1");
    positive(tpdo_wait_s, "drives.tpdo_wait_s");
    positive(sdo_timeout_s, "drives.sdo_timeout_s");
    positive(state_transition_timeout_s, "drives.state_transition_timeout_s");
}

DriveConfig loadDriveConfig(const std::string& path, const DriveConfig& base) {
    DriveConfig c = base;
    const YAML::Node root = loadYamlFile(path);
    const YamlFields f(path);
    if (!root || root.IsNull()) return c;
    f.allowOnly(root, "", {"drives"});
    const YAML::Node n = root["drives"];
    if (!n) return c;
    const std::string key = "drives";
    f.allowOnly(n, key,
                {"shoulder", "elbow", "heartbeat_producer_ms", "heartbeat_consumer_timeout_ms",
                 "master_node_id", "master_heartbeat_ms", "master_heartbeat_timeout_ms",
                 "missing_tpdo_cycles", "tpdo_wait_s", "sdo_timeout_s",
                 "state_transition_timeout_s", "log_interface"});
    f.read(n, key, "heartbeat_producer_ms", c.heartbeat_producer_ms);
    f.read(n, key, "heartbeat_consumer_timeout_ms", c.heartbeat_consumer_timeout_ms);
    f.read(n, key, "master_node_id", c.master_node_id);
    f.read(n, key, "master_heartbeat_ms", c.master_heartbeat_ms);
    f.read(n, key, "master_heartbeat_timeout_ms", c.master_heartbeat_timeout_ms);
    f.read(n, key, "missing_tpdo_cycles", c.missing_tpdo_cycles);
    f.read(n, key, "tpdo_wait_s", c.tpdo_wait_s);
    f.read(n, key, "sdo_timeout_s", c.sdo_timeout_s);
    f.read(n, key, "state_transition_timeout_s", c.state_transition_timeout_s);
    f.read(n, key, "log_interface", c.log_interface);
    for (int j = 0; j < kJoints; ++j) {
        const YAML::Node jn = n[kJointNames[j]];
        if (!jn) continue;
        const std::string k = key + "." + kJointNames[j];
        f.allowOnly(jn, k,
                    {"node_id", "gear_ratio", "encoder_counts_per_motor_rev", "torque_constant",
                     "efficiency", "current_limit", "max_position_step"});
        DriveJointConfig& d = c.joints[j];
        f.read(jn, k, "node_id", d.node_id);
        f.read(jn, k, "gear_ratio", d.gear_ratio);
        f.read(jn, k, "encoder_counts_per_motor_rev", d.encoder_counts_per_motor_rev);
        f.read(jn, k, "torque_constant", d.torque_constant);
        f.read(jn, k, "efficiency", d.efficiency);
        f.read(jn, k, "current_limit", d.current_limit);
        f.read(jn, k, "max_position_step", d.max_position_step);
    }
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("{}: {}", path, e.what()));
    }
    return c;
}

}  // namespace exo::hal
