#pragma once
// Least squares for the impedance fit: solutions that stay defined when some columns carry
// no excitation (a held joint's inertia), and an interval covariance that is honest when the
// residual is autocorrelated (the blocks' sandwich).
#include <vector>

#include <Eigen/Core>

namespace exo {

// The pseudo-inverse of a normal matrix X^T X, its columns scaled to unit diagonal first and
// the directions below `relative_floor` of the largest eigenvalue left out: columns with no
// excitation (or exactly collinear ones) get no weight instead of an arbitrary huge one.
Eigen::MatrixXd normalPseudoInverse(const Eigen::MatrixXd& xtx, double relative_floor = 1e-12);

// The cluster-robust ("sandwich") covariance of the LS parameters of J with residual e, the
// rows grouped in contiguous blocks (block[i]: the block of row i, non-decreasing):
//   (J^T J)^+ (sum_b s_b s_b^T) (J^T J)^+ * G / (G - 1) * (N - 1) / (N - K),  s_b = sum J_i e_i
// with G blocks, N rows, K columns. Blocks much longer than the residual's correlation time
// make it valid however correlated the residual is within them.
Eigen::MatrixXd blockSandwichCovariance(const Eigen::MatrixXd& j, const Eigen::VectorXd& e,
                                        const std::vector<int>& block);

// The 97.5 % quantile of Student's t with `dof` degrees of freedom (the 95 % interval's).
double studentT975(int dof);

}  // namespace exo
