#pragma once
// A subject's upper arm and forearm+hand from body mass and height, using Winter's
// anthropometric tables (Winter, Biomechanics and Motor Control of Human Movement).
#include <string>

namespace exo {

struct Segment {
    double mass = 0.0;         // kg
    double length = 0.0;       // m, proximal joint to distal joint
    double com = 0.0;          // m, centre of mass from the proximal joint
    double inertia_com = 0.0;  // kg m^2, about the centre of mass, normal to the plane
};

struct Anthropometry {
    double body_mass = 0.0;  // kg
    double height = 0.0;     // m
};

struct ArmSegments {
    Segment upper_arm;
    Segment forearm_hand;
};

// The human range a body's figures must lie in.
inline constexpr double kBodyMassMin = 20.0;  // kg
inline constexpr double kBodyMassMax = 250.0;
inline constexpr double kHeightMin = 1.0;  // m
inline constexpr double kHeightMax = 2.3;

// Throws std::invalid_argument when mass or height is outside that range.
ArmSegments armSegmentsFromAnthropometry(const Anthropometry& body);

}  // namespace exo
