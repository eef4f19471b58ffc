#include "hal/epos2/drive_config.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo::hal {

namespace {

struct HomingName {
    const char* name;
    int method;
};
constexpr HomingName kHomingNames[] = {{"negative-limit-switch", 1}, {"positive-limit-switch", 2},
                                       {"positive-stop", -1},        {"negative-stop", -2},
                                       {"index-negative", 33},       {"index-positive", 34},
                                       {"current-position", 35}};

}  // namespace

bool isHomingMethod(int method) {
    for (const HomingName& h : kHomingNames) {
        if (h.method == method) return true;
    }
    return false;
}

const char* homingMethodName(int method) {
    for (const HomingName& h : kHomingNames) {
        if (h.method == method) return h.name;
    }
    return "unknown";
}

std::optional<int> parseHomingMethod(const std::string& text) {
    for (const HomingName& h : kHomingNames) {
        if (text == h.name) return h.method;
    }
    if (const auto number = parseNumberText(text);
        number && *number == std::round(*number) && isHomingMethod(static_cast<int>(*number))) {
        return static_cast<int>(*number);
    }
    return std::nullopt;
}

double DriveJointConfig::countsPerRadian() const {
    return encoder_counts_per_motor_rev * gear_ratio / (2.0 * std::numbers::pi);
}

double DriveJointConfig::rpmPerRadPerSecond() const {
    return gear_ratio * 60.0 / (2.0 * std::numbers::pi);
}

const char* pdoLayoutName(PdoLayout layout) {
    return layout == PdoLayout::Classic ? "classic" : "compact";
}

DriveConfig::DriveConfig() {
    const PlantParams plant{};
    for (int j = 0; j < kJoints; ++j) {
        DriveJointConfig& d = joints[j];
        d.node_id = j + 1;
        d.gear_ratio = plant.actuators[j].gear_ratio;
        d.position_min = plant.limits[j].position_min;
        d.position_max = plant.limits[j].position_max;
    }
    for (int j = 0; j < kJoints; ++j) {
        joints[j].direction = kDefaultDirection[j];
        joints[j].homing_method = kDefaultHomingMethod[j];
        joints[j].home_angle = kDefaultHomeAngle[j];
    }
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
        d.position_min = plant.limits[j].position_min;
        d.position_max = plant.limits[j].position_max;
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
    for (int j = 0; j < kJoints; ++j) {
        const DriveJointConfig& d = joints[j];
        const std::string key = fmt::format("drives.{}", kJointNames[j]);
        if (d.direction != 1 && d.direction != -1) {
            throw std::invalid_argument(fmt::format(
                "{}.direction must be 1 or -1 (-1: the motor turns the joint the other way; got "
                "{})",
                key, d.direction));
        }
        if (!std::isfinite(d.home_angle) || std::fabs(d.home_angle) > 2.0 * std::numbers::pi) {
            throw std::invalid_argument(
                fmt::format("{}.home_angle must be an angle in rad (got {})", key, d.home_angle));
        }
        if (!(d.position_min < d.position_max)) {
            throw std::invalid_argument(
                fmt::format("{}.position_min ({}) must be below position_max ({})", key,
                            d.position_min, d.position_max));
        }
        if (!isHomingMethod(d.homing_method)) {
            throw std::invalid_argument(fmt::format(
                "{}.homing_method must be one of the EPOS2's: 1 (negative limit switch and index), "
                "2 (positive limit switch and index), -1 / -2 (current threshold against the "
                "positive / negative stop and index), 33 / 34 (index, negative / positive), 35 "
                "(where a jig holds the arm at home_angle); got {}",
                key, d.homing_method));
        }
        positive(d.homing_switch_speed, key + ".homing_switch_speed");
        positive(d.homing_zero_speed, key + ".homing_zero_speed");
        positive(d.homing_acceleration, key + ".homing_acceleration");
        positive(d.homing_current_threshold, key + ".homing_current_threshold");
        positive(d.homing_timeout_s, key + ".homing_timeout_s");
        positive(d.continuous_current_limit, key + ".continuous_current_limit");
        if (d.continuous_current_limit > d.current_limit) {
            throw std::invalid_argument(fmt::format(
                "{}.continuous_current_limit ({} A) must not exceed current_limit ({} A)", key,
                d.continuous_current_limit, d.current_limit));
        }
        if (!(d.brake_release_delay_s >= 0.0 && d.brake_release_delay_s <= 1.0) ||
            !(d.brake_engage_delay_s >= 0.0 && d.brake_engage_delay_s <= 1.0)) {
            throw std::invalid_argument(fmt::format(
                "{}.brake_release_delay_s and brake_engage_delay_s must be 0 to 1 s", key));
        }
    }
    if (bitrate < 10000 || bitrate > 1000000) {
        throw std::invalid_argument(fmt::format(
            "drives.bitrate must be a CAN bitrate from 10000 to 1000000 bit/s (got {})", bitrate));
    }
    if (!(bus_load_limit > 0.0 && bus_load_limit < 1.0)) {
        throw std::invalid_argument(
            fmt::format("drives.bus_load_limit must be a share between 0 and 1, e.g. 0.6 (got {})",
                        bus_load_limit));
    }
    positive(velocity_filter_hz, "drives.velocity_filter_hz");
    positive(enable_timeout_s, "drives.enable_timeout_s");
    if (!(software_limit_margin >= 0.0)) {
        throw std::invalid_argument("drives.software_limit_margin must be zero or positive (rad)");
    }
    if (tpdo3_inhibit_100us < 0 || tpdo3_inhibit_100us > 65535) {
        throw std::invalid_argument("drives.tpdo3_inhibit_100us must be 0 to 65535");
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
    if (!(sync_response_s >= 0.0 && sync_response_s < tpdo_wait_s)) {
        throw std::invalid_argument(fmt::format(
            "drives.sync_response_s ({} s) must be zero or more and below tpdo_wait_s ({} s)",
            sync_response_s, tpdo_wait_s));
    }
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
                {"shoulder",
                 "elbow",
                 "heartbeat_producer_ms",
                 "heartbeat_consumer_timeout_ms",
                 "master_node_id",
                 "master_heartbeat_ms",
                 "master_heartbeat_timeout_ms",
                 "missing_tpdo_cycles",
                 "tpdo_wait_s",
                 "sdo_timeout_s",
                 "state_transition_timeout_s",
                 "log_interface",
                 "bitrate",
                 "pdo_mapping",
                 "bus_load_limit",
                 "velocity_filter_hz",
                 "enable_timeout_s",
                 "software_limit_margin",
                 "tpdo3_inhibit_100us",
                 "sync_response_s"});
    f.read(n, key, "sync_response_s", c.sync_response_s);
    f.read(n, key, "bitrate", c.bitrate);
    if (const YAML::Node mapping = n["pdo_mapping"]) {
        std::string name;
        f.read(n, key, "pdo_mapping", name);
        if (name == "classic") {
            c.pdo_layout = PdoLayout::Classic;
        } else if (name == "compact") {
            c.pdo_layout = PdoLayout::Compact;
        } else {
            f.fail(mapping, fmt::format("'drives.pdo_mapping' must be classic (TPDO1 statusword + "
                                        "position, TPDO2 velocity + current) or compact (TPDO1 "
                                        "statusword + position + current); got '{}'",
                                        name));
        }
    }
    f.read(n, key, "bus_load_limit", c.bus_load_limit);
    f.read(n, key, "velocity_filter_hz", c.velocity_filter_hz);
    f.read(n, key, "enable_timeout_s", c.enable_timeout_s);
    f.read(n, key, "software_limit_margin", c.software_limit_margin);
    f.read(n, key, "tpdo3_inhibit_100us", c.tpdo3_inhibit_100us);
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
                    {"node_id",
                     "gear_ratio",
                     "encoder_counts_per_motor_rev",
                     "torque_constant",
                     "efficiency",
                     "current_limit",
                     "continuous_current_limit",
                     "max_position_step",
                     "direction",
                     "home_angle",
                     "position_min",
                     "position_max",
                     "homing_method",
                     "homing_switch_speed",
                     "homing_zero_speed",
                     "homing_acceleration",
                     "homing_current_threshold",
                     "homing_timeout_s",
                     "brake_release_delay_s",
                     "brake_engage_delay_s"});
        DriveJointConfig& d = c.joints[j];
        f.read(jn, k, "node_id", d.node_id);
        f.read(jn, k, "gear_ratio", d.gear_ratio);
        f.read(jn, k, "encoder_counts_per_motor_rev", d.encoder_counts_per_motor_rev);
        f.read(jn, k, "torque_constant", d.torque_constant);
        f.read(jn, k, "efficiency", d.efficiency);
        f.read(jn, k, "current_limit", d.current_limit);
        f.read(jn, k, "max_position_step", d.max_position_step);
        f.read(jn, k, "continuous_current_limit", d.continuous_current_limit);
        f.read(jn, k, "direction", d.direction);
        f.read(jn, k, "home_angle", d.home_angle);
        f.read(jn, k, "position_min", d.position_min);
        f.read(jn, k, "position_max", d.position_max);
        if (const YAML::Node method = jn["homing_method"]) {
            std::string text;
            f.read(jn, k, "homing_method", text);
            const std::optional<int> parsed = parseHomingMethod(text);
            if (!parsed) {
                f.fail(method,
                       fmt::format("'{}.homing_method': '{}' is none of negative-limit-switch "
                                   "(1), positive-limit-switch (2), positive-stop (-1), "
                                   "negative-stop (-2), index-negative (33), "
                                   "index-positive (34), current-position (35)",
                                   k, text));
            }
            d.homing_method = *parsed;
        }
        f.read(jn, k, "homing_switch_speed", d.homing_switch_speed);
        f.read(jn, k, "homing_zero_speed", d.homing_zero_speed);
        f.read(jn, k, "homing_acceleration", d.homing_acceleration);
        f.read(jn, k, "homing_current_threshold", d.homing_current_threshold);
        f.read(jn, k, "homing_timeout_s", d.homing_timeout_s);
        f.read(jn, k, "brake_release_delay_s", d.brake_release_delay_s);
        f.read(jn, k, "brake_engage_delay_s", d.brake_engage_delay_s);
    }
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("{}: {}", path, e.what()));
    }
    return c;
}

}  // namespace exo::hal
