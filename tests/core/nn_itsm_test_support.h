#pragma once
// Helpers shared by the NN-ITSM tests: a controller with given weights, inputs.
#include <random>
#include <vector>

#include "core/control/learned_state_blob.h"
#include "core/control/nn_itsm_controller.h"

namespace exo::test {

inline ControlInput inputAt(double t, Vec2 q, Vec2 dq) {
    return {t, q, dq, desiredAt(paperProtocol(), t)};
}

// Random weights and theta in [-scale, scale], loaded through the public blob path.
inline void loadRandomState(NnItsmController& c, unsigned seed, double scale) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-scale, scale);
    LearnedState s;
    s.kind = "nn-itsm";
    s.joints = 2;
    const auto& h = c.params().hidden;
    s.shape = {static_cast<std::uint32_t>(h.M), static_cast<std::uint32_t>(h.C),
               static_cast<std::uint32_t>(h.G), static_cast<std::uint32_t>(h.D)};
    s.values.resize(static_cast<std::size_t>(c.adaptiveState().size()));
    for (auto& v : s.values) v = u(rng);
    c.loadLearnedState(encodeLearnedState(s));
}

}  // namespace exo::test
