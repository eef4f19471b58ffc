#include "services/impedance/joint_fit.h"

#include <algorithm>
#include <cmath>

#include "core/estimate/least_squares.h"

namespace exo::services {
namespace {

// Columns: K (q), -K q0 (1), B (dq), R (the reflex), then the arm's rigid-body terms,
// linear in its unknown lumped parameters (the ExoRegressor's theta_1..6 of the subject):
//   shoulder: ddq1, ddq2, 2 c2 ddq1 + c2 ddq2 - s2 (2 dq1 dq2 + dq2^2), g s1, g s12
//   elbow:    ddq1 + ddq2, c2 ddq1 + s2 dq1^2, g s12
constexpr int kStiffness = 0, kOffset = 1, kDamping = 2, kReflex = 3, kFirstRigid = 4;

int columnCount(int joint) { return joint == 0 ? kFirstRigid + 5 : kFirstRigid + 3; }

double reflex(double dq, double threshold) {
    const double excess = std::fabs(dq) - threshold;
    return excess > 0.0 ? std::copysign(excess, dq) : 0.0;
}

// The reflex column: the kernel-smoothed max(0, |v| - v_th) sign(v) of the full-rate velocity.
double reflexColumn(const ArmSamples& all, const ArmSample& row, int joint, double threshold) {
    return all.smoothed(joint, row, [threshold](double v) { return reflex(v, threshold); });
}

// Its derivative in the threshold, without the gain: -sign(v) where |v| > v_th, smoothed.
double thresholdColumn(const ArmSamples& all, const ArmSample& row, int joint, double threshold) {
    return all.smoothed(joint, row, [threshold](double v) {
        return std::fabs(v) > threshold ? -std::copysign(1.0, v) : 0.0;
    });
}

void fixedColumns(const ArmSample& a, int joint, double g, Eigen::Ref<Eigen::VectorXd> x) {
    const double s1 = a.sin1, s12 = a.sin12;
    const double c2 = std::cos(a.q[1]), s2 = std::sin(a.q[1]);
    x[kStiffness] = a.q[joint];
    x[kOffset] = 1.0;
    x[kDamping] = a.dq[joint];
    x[kReflex] = 0.0;
    if (joint == 0) {
        x[4] = a.ddq[0];
        x[5] = a.ddq[1];
        x[6] = 2.0 * c2 * a.ddq[0] + c2 * a.ddq[1] -
               s2 * (2.0 * a.dq[0] * a.dq[1] + a.dq[1] * a.dq[1]);
        x[7] = g * s1;
        x[8] = g * s12;
    } else {
        x[4] = a.ddq[0] + a.ddq[1];
        x[5] = c2 * a.ddq[0] + s2 * a.dq[0] * a.dq[0];
        x[6] = g * s12;
    }
}

struct Problem {
    const ArmSamples* all = nullptr;
    const std::vector<ArmSample>* rows = nullptr;
    int joint = 0;
    Eigen::MatrixXd x;  // rows x columns, the reflex column filled per threshold
    Eigen::VectorXd y;
    Eigen::VectorXd dq;
    Eigen::MatrixXd xtx_fixed;  // X^T X with the reflex column zero
    Eigen::VectorXd xty_fixed;
    double yty = 0.0;
};

struct Solution {
    double threshold = 0.0;
    Eigen::VectorXd theta;
    double rss = 0.0;
};

// The normal equations at `threshold`: only the reflex column's products are new.
Solution solveAt(const Problem& p, double threshold) {
    const Eigen::Index n = p.x.rows();
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        r[i] = reflexColumn(*p.all, (*p.rows)[static_cast<std::size_t>(i)], p.joint, threshold);
    }
    Eigen::MatrixXd xtx = p.xtx_fixed;
    Eigen::VectorXd xty = p.xty_fixed;
    const Eigen::VectorXd cross = p.x.transpose() * r;
    xtx.col(kReflex) = cross;
    xtx.row(kReflex) = cross.transpose();
    xtx(kReflex, kReflex) = r.squaredNorm();
    xty[kReflex] = r.dot(p.y);
    Solution s;
    s.threshold = threshold;
    s.theta = normalPseudoInverse(xtx) * xty;
    s.rss = std::max(0.0, p.yty - 2.0 * s.theta.dot(xty) + s.theta.dot(xtx * s.theta));
    return s;
}

// The threshold minimising the residual: a grid over [low, high], then a golden-section
// search in the best grid cell down to 1e-3 rad/s; with `near`, only the golden section
// within a grid step of it.
Solution searchThreshold(const Problem& p, double low, double high, std::optional<double> near) {
    constexpr int kGrid = 40;
    const double step = (high - low) / kGrid;
    double a = 0.0, b = 0.0;
    Solution best;
    if (near) {
        a = std::max(low, *near - step);
        b = std::min(high, *near + step);
        best = solveAt(p, std::clamp(*near, low, high));
    } else {
        best = solveAt(p, low);
        int best_index = 0;
        for (int i = 1; i <= kGrid; ++i) {
            Solution s = solveAt(p, low + step * i);
            if (s.rss < best.rss) {
                best = std::move(s);
                best_index = i;
            }
        }
        a = low + step * std::max(0, best_index - 1);
        b = low + step * std::min(kGrid, best_index + 1);
    }
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    Solution sc = solveAt(p, c), sd = solveAt(p, d);
    while (b - a > 1e-3) {
        if (sc.rss < sd.rss) {
            b = d;
            d = c;
            sd = std::move(sc);
            c = b - ratio * (b - a);
            sc = solveAt(p, c);
        } else {
            a = c;
            c = d;
            sc = std::move(sd);
            d = a + ratio * (b - a);
            sd = solveAt(p, d);
        }
    }
    for (Solution* s : {&sc, &sd}) {
        if (s->rss < best.rss) best = std::move(*s);
    }
    return best;
}

EstimateFigure figure(double value, double sd, double t, double low = -INFINITY,
                      double high = INFINITY) {
    return {value, std::max(low, value - t * sd), std::min(high, value + t * sd)};
}

}  // namespace

JointFit fitJoint(const ArmSamples& all, const std::vector<ArmSample>& rows, int joint,
                  double gravity, double block_s, double min_threshold,
                  std::optional<double> near) {
    const int k = columnCount(joint);
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
    Problem p;
    p.all = &all;
    p.rows = &rows;
    p.joint = joint;
    p.x.resize(n, k);
    p.y.resize(n);
    p.dq.resize(n);
    double peak_speed = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::VectorXd col(k);
        fixedColumns(rows[i], joint, gravity, col);
        p.x.row(i) = col.transpose();
        p.y[i] = rows[i].tau[joint];
        p.dq[i] = rows[i].dq[joint];
        peak_speed = std::max(peak_speed, std::fabs(p.dq[i]));
    }
    p.xtx_fixed = p.x.transpose() * p.x;
    p.xty_fixed = p.x.transpose() * p.y;
    p.yty = p.y.squaredNorm();
    // Near 0 the reflex column would be the damper's own: the search keeps above the speeds
    // meant to be passive (an assessment's slow stretches).
    const double high = 0.9 * peak_speed;
    const double low = std::min(min_threshold, 0.5 * high);
    const Solution best = searchThreshold(p, low, high, near);

    // The fit at the optimum, and the threshold's column of its linearisation:
    // d(R rho) / d v_th = -R sign(dq) where |dq| > v_th.
    const double gain = best.theta[kReflex];
    Eigen::MatrixXd jac(n, k + 1);
    JointFit out;
    out.fitted.resize(rows.size());
    out.reflex.resize(rows.size());
    Eigen::VectorXd e(n);
    std::vector<int> block(rows.size());
    const double t0 = n > 0 ? rows.front().t : 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const ArmSample& row = rows[static_cast<std::size_t>(i)];
        p.x(i, kReflex) = reflexColumn(all, row, joint, best.threshold);
        jac.row(i).head(k) = p.x.row(i);
        jac(i, k) = gain * thresholdColumn(all, row, joint, best.threshold);
        out.fitted[i] = p.x.row(i).dot(best.theta);
        out.reflex[i] = gain * p.x(i, kReflex);
        e[i] = p.y[i] - out.fitted[i];
        block[i] = static_cast<int>(std::floor((rows[i].t - t0) / block_s));
    }
    const Eigen::MatrixXd cov = blockSandwichCovariance(jac, e, block);
    const int blocks = n > 0 ? block.back() - block.front() + 1 : 0;
    const double t = studentT975(std::max(1, blocks - 1));
    const auto sd = [&](int i) { return std::sqrt(std::max(0.0, cov(i, i))); };

    const double stiffness = best.theta[kStiffness], offset = best.theta[kOffset];
    // q0 = -offset / K, by the delta method: grad = (offset / K^2, -1 / K).
    const double q0 = stiffness != 0.0 ? -offset / stiffness : 0.0;
    Eigen::Vector2d grad(offset / (stiffness * stiffness), -1.0 / stiffness);
    Eigen::Matrix2d c2;
    c2 << cov(kStiffness, kStiffness), cov(kStiffness, kOffset), cov(kOffset, kStiffness),
        cov(kOffset, kOffset);
    out.value = {stiffness, best.theta[kDamping], q0, gain, best.threshold};
    out.sd = {sd(kStiffness), sd(kDamping), std::sqrt(std::max(0.0, grad.dot(c2 * grad))),
              sd(kReflex), sd(k)};
    out.t = t;
    out.threshold_low = low;
    out.threshold_high = high;
    JointImpedance& f = out.figures;
    f = withSystematic(out, {});
    const double mean = n > 0 ? p.y.mean() : 0.0;
    const double tss = (p.y.array() - mean).square().sum();
    f.r2 = tss > 0.0 ? 1.0 - e.squaredNorm() / tss : 0.0;
    out.residual_rms = n > 0 ? std::sqrt(e.squaredNorm() / static_cast<double>(n)) : 0.0;
    return out;
}

JointImpedance withSystematic(const JointFit& fit, const std::vector<JointFit>& variants) {
    std::array<double, kFigureCount> sd = fit.sd;
    for (int i = 0; i < kFigureCount; ++i) {
        double shift = 0.0;
        for (const JointFit& v : variants) {
            shift = std::max(shift, std::fabs(v.value[i] - fit.value[i]));
        }
        sd[i] = std::hypot(sd[i], shift);
    }
    JointImpedance f = fit.figures;
    f.fitted = true;
    const double t = fit.t;
    f.stiffness = figure(fit.value[kFigStiffness], sd[kFigStiffness], t);
    f.damping = figure(fit.value[kFigDamping], sd[kFigDamping], t);
    f.rest_angle = figure(fit.value[kFigRestAngle], sd[kFigRestAngle], t);
    f.reflex_gain = figure(fit.value[kFigReflexGain], sd[kFigReflexGain], t);
    // Without a reflex the threshold is not identified: its interval is the range searched
    // (threshold_identified = false says so, in the JSON too).
    f.threshold_identified = f.reflex_gain.ci_low > 0.0 || f.reflex_gain.ci_high < 0.0;
    if (f.threshold_identified) {
        f.reflex_threshold = figure(fit.value[kFigThreshold], sd[kFigThreshold], t,
                                    fit.threshold_low, fit.threshold_high);
    } else {
        f.reflex_threshold = {fit.value[kFigThreshold], fit.threshold_low, fit.threshold_high};
    }
    return f;
}

}  // namespace exo::services
