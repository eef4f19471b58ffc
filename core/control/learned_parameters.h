#pragma once
// The adaptive estimate theta_hat of a seed-001 controller, with its learned-state blob:
// kind, joints, shape = {parameter count, plant code} and the values. A blob for another
// controller, plant or parameter count is refused with a message that says which.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/linear_model.h"

namespace exo {

class LearnedParameters {
  public:
    // Throws std::invalid_argument when initial does not have the model's parameter count.
    LearnedParameters(std::string_view kind, const LinearModel& model, const ParamVector& initial);

    ParamVector& value() noexcept { return theta_; }
    const ParamVector& value() const noexcept { return theta_; }
    std::span<const double> span() const noexcept {
        return {theta_.data(), static_cast<std::size_t>(theta_.size())};
    }
    // Back to the initial estimate: nothing learned.
    void clear() noexcept { theta_ = initial_; }

    std::vector<std::uint8_t> save() const;
    // Throws LearnedStateError when the blob does not fit.
    void load(std::span<const std::uint8_t> blob);

  private:
    std::string kind_;
    std::string plant_;
    std::uint32_t plant_code_;
    ParamVector initial_;
    ParamVector theta_;
};

}  // namespace exo
