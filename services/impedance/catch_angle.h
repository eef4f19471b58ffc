#pragma once
// The Tardieu-style catch angle of an assessment: in the fast stretches toward smaller angles,
// the fast-minus-slow resistance (the arm's torque less the fit's spring, damper and rigid
// terms, i.e. what only speed adds) first reaching half its plateau, averaged over those
// stretches. None when the reflex gain's interval contains 0 or the plateau is within the
// residual's noise.
#include <optional>
#include <vector>

#include "services/impedance/joint_fit.h"

namespace exo::services {

// `segment[i]`: the index in `segments` of rows[i]'s segment.
std::optional<double> catchAngle(const std::vector<ArmSample>& rows,
                                 const std::vector<int>& segment,
                                 const std::vector<AssessmentSegment>& segments, int joint,
                                 const JointFit& fit);

}  // namespace exo::services
