#include "core/estimate/least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/students_t.hpp>

namespace exo {

Eigen::MatrixXd normalPseudoInverse(const Eigen::MatrixXd& xtx, double relative_floor) {
    const Eigen::Index p = xtx.rows();
    Eigen::VectorXd scale(p);
    for (Eigen::Index i = 0; i < p; ++i) {
        scale[i] = xtx(i, i) > 0.0 ? 1.0 / std::sqrt(xtx(i, i)) : 0.0;
    }
    const Eigen::MatrixXd scaled = scale.asDiagonal() * xtx * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
    const Eigen::VectorXd& values = eig.eigenvalues();
    const double floor = relative_floor * std::max(values.maxCoeff(), 0.0);
    Eigen::VectorXd inverse(p);
    for (Eigen::Index i = 0; i < p; ++i) inverse[i] = values[i] > floor ? 1.0 / values[i] : 0.0;
    const Eigen::MatrixXd& v = eig.eigenvectors();
    return scale.asDiagonal() * (v * inverse.asDiagonal() * v.transpose()) * scale.asDiagonal();
}

Eigen::MatrixXd blockSandwichCovariance(const Eigen::MatrixXd& j, const Eigen::VectorXd& e,
                                        const std::vector<int>& block) {
    const Eigen::Index n = j.rows(), k = j.cols();
    if (static_cast<Eigen::Index>(block.size()) != n || e.size() != n) {
        throw std::invalid_argument("blockSandwichCovariance: rows, residuals and blocks differ");
    }
    Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd score = Eigen::VectorXd::Zero(k);
    int blocks = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
        if (i > 0 && block[i] != block[i - 1]) {
            meat.selfadjointView<Eigen::Lower>().rankUpdate(score);
            score.setZero();
        }
        if (i == 0 || block[i] != block[i - 1]) ++blocks;
        score += j.row(i).transpose() * e[i];
    }
    if (n > 0) meat.selfadjointView<Eigen::Lower>().rankUpdate(score);
    meat = meat.selfadjointView<Eigen::Lower>();
    const Eigen::MatrixXd bread = normalPseudoInverse(j.transpose() * j);
    double correction = 1.0;
    if (blocks > 1 && n > k) {
        correction = static_cast<double>(blocks) / (blocks - 1) * static_cast<double>(n - 1) /
                     static_cast<double>(n - k);
    }
    return bread * meat * bread * correction;
}

double studentT975(int dof) {
    if (dof < 1) return std::numeric_limits<double>::infinity();
    return boost::math::quantile(boost::math::students_t(static_cast<double>(dof)), 0.975);
}

}  // namespace exo
