#include "core/control/learned_parameters.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/control/learned_state_blob.h"

namespace exo {
namespace {

std::uint32_t plantCode(std::string_view plant) { return plant == "exo" ? 0u : 1u; }
const char* plantOfCode(std::uint32_t code) { return code == 0u ? "exo" : "payload-arm"; }

}  // namespace

LearnedParameters::LearnedParameters(std::string_view kind, const LinearModel& model,
                                     const ParamVector& initial)
    : kind_(kind),
      plant_(model.plantName()),
      plant_code_(plantCode(model.plantName())),
      initial_(initial),
      theta_(initial) {
    if (initial.size() != model.parameterCount()) {
        throw std::invalid_argument(fmt::format("{}: {} initial parameters for a model with {}",
                                                kind, initial.size(), model.parameterCount()));
    }
}

std::vector<std::uint8_t> LearnedParameters::save() const {
    LearnedState s;
    s.kind = kind_;
    s.joints = kJoints;
    s.shape = {static_cast<std::uint32_t>(theta_.size()), plant_code_};
    s.values.assign(theta_.data(), theta_.data() + theta_.size());
    return encodeLearnedState(s);
}

void LearnedParameters::load(std::span<const std::uint8_t> blob) {
    const LearnedState s = decodeLearnedState(blob);
    if (s.kind != kind_) {
        throw LearnedStateError(
            fmt::format("learned state is for controller '{}', not '{}'", s.kind, kind_));
    }
    if (s.joints != kJoints) {
        throw LearnedStateError(fmt::format(
            "learned state is for {} joints; this controller drives {}", s.joints, kJoints));
    }
    if (s.shape.size() != 2 || s.shape[1] > 1u) {
        throw LearnedStateError("learned state has no {parameter count, plant} shape");
    }
    if (s.shape[1] != plant_code_) {
        throw LearnedStateError(fmt::format("learned state is for the plant '{}', not '{}'",
                                            plantOfCode(s.shape[1]), plant_));
    }
    if (s.shape[0] != static_cast<std::uint32_t>(theta_.size()) ||
        s.values.size() != static_cast<std::size_t>(theta_.size())) {
        throw LearnedStateError(
            fmt::format("learned state holds {} parameters; this controller estimates {}",
                        s.values.size(), theta_.size()));
    }
    for (std::size_t i = 0; i < s.values.size(); ++i) {
        if (!std::isfinite(s.values[i])) {
            throw LearnedStateError(
                fmt::format("learned state holds a non-finite value at index {}", i));
        }
    }
    for (Eigen::Index i = 0; i < theta_.size(); ++i) theta_[i] = s.values[i];
}

}  // namespace exo
