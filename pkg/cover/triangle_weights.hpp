// SPDX-License-Identifier: MIT
// triangle_weights.hpp: TriangleWeights, the three linear (barycentric) shape functions of a mesh
// triangle, which are the NMM weight functions of every manifold element cut from it.
#pragma once

#include <array>

#include "core/math.hpp"

namespace capnmm {

/// TriangleWeights: w_k(x) = g_k . (x - v_{k+1}), k = 0, 1, 2, with w_k(v_j) = delta_kj and
/// sum_k w_k = 1 (partition of unity); w_k is dimensionless, its gradient g_k constant [1/m].
class TriangleWeights {
 public:
  /// `v`: the triangle's vertices [m], anticlockwise, non-degenerate.
  explicit TriangleWeights(const std::array<Vec2, 3>& v) : v_(v) {
    area_ = 0.5 * cross(v[1] - v[0], v[2] - v[0]);
    for (int k = 0; k < 3; ++k) grad_[k] = perpLeft(v[(k + 2) % 3] - v[(k + 1) % 3]) / (2 * area_);
  }

  /// w_k(p), dimensionless.
  Real value(int k, const Vec2& p) const { return grad_[k].dot(p - v_[(k + 1) % 3]); }
  /// (w_0, w_1, w_2)(p).
  Eigen::Matrix<Real, 3, 1> values(const Vec2& p) const {
    return {value(0, p), value(1, p), value(2, p)};
  }
  /// Constant gradient of w_k [1/m].
  const Vec2& gradient(int k) const { return grad_[k]; }
  /// The triangle's vertex k [m].
  const Vec2& vertex(int k) const { return v_[k]; }
  /// The triangle's area [m^2].
  Real triangleArea() const { return area_; }

 private:
  std::array<Vec2, 3> v_;
  std::array<Vec2, 3> grad_;
  Real area_ = 0;
};

}  // namespace capnmm
