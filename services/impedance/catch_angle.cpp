#include "services/impedance/catch_angle.h"

#include <algorithm>
#include <cmath>

namespace exo::services {

std::optional<double> catchAngle(const std::vector<ArmSample>& rows,
                                 const std::vector<int>& segment,
                                 const std::vector<AssessmentSegment>& segments, int joint,
                                 const JointFit& fit) {
    if (!(fit.figures.reflex_gain.ci_low > 0.0)) return std::nullopt;
    double sum = 0.0;
    int found = 0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const AssessmentSegment& seg = segments[s];
        if (seg.joint != joint || seg.band != AssessmentBand::Fast || seg.velocity >= 0.0) continue;
        // The resistance speed adds, positive against the motion, over the stretch.
        std::vector<std::size_t> idx;
        std::vector<double> extra;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (segment[i] != static_cast<int>(s)) continue;
            idx.push_back(i);
            extra.push_back(-(rows[i].tau[joint] - fit.fitted[i] + fit.reflex[i]));
        }
        if (idx.empty()) continue;
        // The constant-velocity part, at the speed reached (a spring's growing load leaves the
        // PD a little behind the protocol's speed).
        double top = 0.0;
        for (const std::size_t i : idx) top = std::max(top, std::fabs(rows[i].dq[joint]));
        std::vector<double> plateau;
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (std::fabs(rows[idx[k]].dq[joint]) > 0.95 * top) {
                plateau.push_back(extra[k]);
            }
        }
        if (plateau.empty()) continue;
        std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
        const double level = plateau[plateau.size() / 2];
        if (!(level > 3.0 * fit.residual_rms)) continue;  // no jump above the noise
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (extra[k] >= 0.5 * level) {
                sum += rows[idx[k]].q[joint];
                ++found;
                break;
            }
        }
    }
    if (found == 0) return std::nullopt;
    return sum / found;
}

}  // namespace exo::services
