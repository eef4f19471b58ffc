// CanExo's sequences, stepped by the real-time cycle: each drive's enable (CiA 402) and brake
// release, the brake's engage at a stop, and the homing (its statusword followed, where the
// drive turned back and its index). Everything here is noexcept and allocation-free.
#include "hal/can_exo.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {

void CanExo::stepSequences() noexcept {
    if (state_ != HardwareState::Active) return;
    for (int j = 0; j < kJoints; ++j) {
        Channel& c = channels_[j];
        const DriveJointConfig& d = config_.joints[j];
        switch (c.phase) {
            case Phase::Enabling: {
                if (!c.status_since_start) break;  // no statusword of this cycle yet
                const std::uint16_t cw = c.driver.update(c.statusword, now_);
                if (c.driver.reached()) {
                    c.phase = Phase::Holding;
                    c.phase_since = now_;
                } else if (c.driver.timedOut()) {
                    trip(FaultCode::DriveFault, j, c.statusword,
                         "drive %s (node %d): not enabled within %.0f ms (still '%s', statusword "
                         "0x%04X)",
                         kJointNames[j], d.node_id, config_.enable_timeout_s * 1e3,
                         cia402::stateName(c.driver.stuckIn()), c.statusword);
                    return;
                } else {
                    sendControl(j, cw, false);
                }
                break;
            }
            case Phase::Holding:
                // The hold's current has flowed for a cycle on the engaged brake: release it.
                sendControl(j, cia402::kEnableOperation, true);
                c.phase = Phase::Releasing;
                c.phase_since = now_;
                break;
            case Phase::Releasing:
                if (now_ - c.phase_since >= d.brake_release_delay_s - 1e-9) {
                    c.phase = Phase::Released;
                    if (j == homing_joint_) {
                        // The drive holds its position by itself: start its homing (bit 4).
                        sendControl(j, cia402::kEnableOperation | epos2::kControlHomingStart, true);
                        c.phase = Phase::Homing;
                        homing_.stage = HomingProgress::Stage::Running;
                        homing_.started_at = now_ - epoch_;
                    }
                }
                break;
            case Phase::Homing:
                stepHoming(j);
                if (state_ == HardwareState::Error) return;
                break;
            case Phase::Engaging:
                if (now_ - c.phase_since >= d.brake_engage_delay_s - 1e-9) {
                    c.phase = Phase::Engaged;
                }
                break;
            case Phase::Off:
            case Phase::Released:
            case Phase::Engaged:
            case Phase::Homed:
                break;
        }
    }
}

// The drive's statusword says where its homing is; a timeout is ours.
void CanExo::stepHoming(int joint) noexcept {
    Channel& c = channels_[joint];
    const DriveJointConfig& d = config_.joints[joint];
    if ((c.statusword & epos2::kStatusHomingError) != 0) {
        trip(FaultCode::DriveFault, joint, c.statusword,
             "drive %s (node %d): homing error (statusword 0x%04X, method %d %s): check the "
             "switch's wiring and the motor's direction",
             kJointNames[joint], d.node_id, c.statusword, d.homing_method,
             homingMethodName(d.homing_method));
        return;
    }
    if ((c.statusword & epos2::kStatusHomingAttained) != 0 &&
        (c.statusword & epos2::kStatusTargetReached) != 0) {
        c.phase = Phase::Homed;
        homing_.stage = HomingProgress::Stage::Attained;
        return;
    }
    if (now_ - c.phase_since > d.homing_timeout_s) {
        trip(FaultCode::DriveFault, joint, c.statusword,
             "drive %s (node %d): homing not attained within %.0f s (statusword 0x%04X)",
             kJointNames[joint], d.node_id, d.homing_timeout_s, c.statusword);
    }
}

// Where the homing joint turned back last (its switch, or its stop), and its home in the same
// counts: the TPDO that first says "attained" carries the drive's new zero, a cycle's motion
// past the last count before it.
void CanExo::followHoming(int joint, std::int32_t previous_counts) noexcept {
    Channel& c = channels_[joint];
    const double motion = static_cast<double>(c.position) - previous_counts;
    const bool attained = (c.statusword & epos2::kStatusHomingAttained) != 0;
    if (attained) {
        if (homing_.attained_samples < kRezeroSamples) ++homing_.attained_samples;
        if (!homing_.have_index) {  // the first TPDO in the drive's new counts
            homing_.index_counts =
                previous_counts + static_cast<std::int32_t>(c.last_motion) - c.position;
            homing_.have_index = true;
        }
        return;
    }
    // The switch's edge as the drive leaves it (TPDO3): the reference of the switch methods.
    constexpr std::uint16_t kSwitches = (1u << epos2::kInputFunctionNegativeLimitSwitch) |
                                        (1u << epos2::kInputFunctionPositiveLimitSwitch);
    const bool on_switch = (c.inputs & kSwitches) != 0;
    if (c.homing_on_switch && !on_switch) {
        homing_.reference_counts = c.position;
        homing_.have_reference = true;
        homing_.reference_is_switch = true;
    }
    c.homing_on_switch = on_switch;
    // Without a switch (against a stop): where the drive turned back.
    if (!homing_.reference_is_switch && c.last_motion != 0.0 && motion != 0.0 &&
        (motion > 0.0) != (c.last_motion > 0.0)) {
        homing_.reference_counts = previous_counts;
        homing_.have_reference = true;
    }
    if (motion != 0.0) c.last_motion = motion;
}

BrakeState CanExo::brakeState() const noexcept {
    bool all_released = true;
    bool any_engaging = false;
    bool any_releasing = false;
    for (const Channel& c : channels_) {
        if (!c.in_use) continue;
        all_released = all_released && (c.phase == Phase::Released || c.phase == Phase::Homing ||
                                        c.phase == Phase::Homed);
        any_engaging = any_engaging || c.phase == Phase::Engaging;
        any_releasing = any_releasing || c.phase == Phase::Releasing || c.phase == Phase::Holding ||
                        c.phase == Phase::Enabling;
    }
    if (all_released) return BrakeState::Released;
    if (any_engaging) return BrakeState::Engaging;
    if (any_releasing) return BrakeState::Releasing;
    return BrakeState::Engaged;
}

}  // namespace exo::hal
