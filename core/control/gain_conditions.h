#pragma once
// The gain conditions of seed 001 for the Berghuis controller:
//   (4) lambda0 < min{ Kd_m / (3 M_M + 2 C_M), 4 Kp_m / (Kd_M + Kd_m) }  (convergence)
//   (7) lambda0^2 < 4 M_m Kp_m / M_M^2                                  (exponential)
// with M_m <= ||M(q)|| <= M_M and ||C(q, x)|| <= C_M ||x|| (6) over every q and every
// parameter vector in a box. M and C are linear in theta, so the extreme singular values
// over the box are taken at its corners (sigma_max is convex in theta, and for the
// symmetric positive definite M, sigma_min = lambda_min is concave); q and the direction
// of x are sampled on grids.
#include "core/math/types.h"
#include "core/model/linear_model.h"

namespace exo {

struct ModelBounds {
    double M_m = 0.0;  // min over q and the box of sigma_min(M)
    double M_M = 0.0;  // max of sigma_max(M)
    double C_M = 0.0;  // max of sigma_max(C(q, x)) over unit x
};

struct BoundsGrid {
    int q1_points = 24;         // over [-pi, pi)
    int q2_points = 360;        // over [-pi, pi)
    int direction_points = 90;  // unit x over half a circle (C(q, -x) = -C(q, x))
};

// Throws std::invalid_argument when lo and hi do not fit the model or lo > hi.
ModelBounds modelBounds(const LinearModel& model, const ParamVector& lo, const ParamVector& hi,
                        const BoundsGrid& grid = {});

struct GainVerdict {
    double kd_m = 0.0, kd_M = 0.0, kp_m = 0.0;
    double damping_bound = 0.0;    // Kd_m / (3 M_M + 2 C_M)
    double stiffness_bound = 0.0;  // 4 Kp_m / (Kd_M + Kd_m)
    double lambda0_max_4 = 0.0;    // the smaller of the two
    double lambda0_max_7 = 0.0;    // sqrt(4 M_m Kp_m) / M_M
    bool holds_4 = false;
    bool holds_7 = false;
};

// Kp = diag(kp), Kd = diag(kd).
GainVerdict checkGains(const ModelBounds& bounds, double lambda0, const Vec2& kp, const Vec2& kd);

// Both singular values of a 2x2 matrix, largest first, in closed form.
Vec2 singularValues(const Mat2& a) noexcept;

}  // namespace exo
