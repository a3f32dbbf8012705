// SPDX-License-Identifier: MIT
// point_weights.hpp: PointWeights, the partition-of-unity weights of one material point of a
// grain's NMM cover (reference position), used to read the displacement there and to transfer a
// point force to the patch DOFs. 2D, per unit thickness, SI.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "cover/physical_cover.hpp"

namespace capnmm {

/// PointWeights: the three patches of the element containing a reference point X and their
/// weights w_k(X) (sum 1).
struct PointWeights {
  std::array<std::size_t, 3> patches{0, 0, 0};  ///< physical patch ids
  Eigen::Matrix<Real, 3, 1> weights{0, 0, 0};   ///< w_k(X) [-]
};

/// Weights at reference point X (the element found by PhysicalCover::elementAt); throws
/// std::out_of_range if X is not in the grain.
PointWeights pointWeights(const PhysicalCover& cover, const Vec2& X);

/// u(X) = sum_k w_k(X) u_k [m].
Vec2 displacementAt(const PointWeights& pw, const Eigen::VectorXd& u);

/// f_{patch k} += w_k(X) F: a point force F [N/m] at the material point X. Sum_k f_k = F and,
/// since sum_k w_k(X) X_k = X (X_k the patch node positions), sum_k X_k x f_k = X x F.
void addPointForce(const PointWeights& pw, const Vec2& F, Eigen::VectorXd& f);

/// Same, locating X in `cover` first.
void addPointForce(const PhysicalCover& cover, const Vec2& X, const Vec2& F, Eigen::VectorXd& f);

}  // namespace capnmm
