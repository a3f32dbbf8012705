// SPDX-License-Identifier: MIT
// manifold_element.hpp: ManifoldElement, one piece of (mesh triangle ∩ grain) with the triangle's
// linear weight functions and its exact area, centroid and second moments.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "cover/simplex_integration.hpp"
#include "cover/triangle_weights.hpp"

namespace capnmm {

/// ManifoldElement: a convex polygon cut from mesh triangle `triangle()`; its displacement is
/// u(x) = sum_k w_k(x) u_{patch k}, with w_k the triangle's barycentric weights (2D, SI).
class ManifoldElement {
 public:
  /// `nodes`/`vertices`: the mesh triangle's node ids and positions [m], anticlockwise;
  /// `polygon`: the piece [m], anticlockwise, inside the triangle, positive area.
  ManifoldElement(std::size_t triangle, const std::array<std::size_t, 3>& nodes,
                  const std::array<Vec2, 3>& vertices, std::vector<Vec2> polygon);

  std::size_t triangle() const { return triangle_; }  ///< mesh triangle id
  /// Mesh node id of weight k (the centre of the mathematical patch it belongs to).
  const std::array<std::size_t, 3>& nodes() const { return nodes_; }
  /// Physical patch id (in the grain's PhysicalCover) of weight k.
  const std::array<std::size_t, 3>& patches() const { return patches_; }
  const std::vector<Vec2>& polygon() const { return polygon_; }  ///< the piece [m]
  const TriangleWeights& weights() const { return weights_; }

  Real area() const { return area_; }                 ///< [m^2]
  const Vec2& centroid() const { return centroid_; }  ///< [m]
  /// Integral over the element of (x - c)(x - c)^T, c the centroid [m^4].
  const Mat2& secondMoment() const { return secondMoment_; }

  /// True if p is inside the (convex) piece or within `tol` [m] of it.
  bool contains(const Vec2& p, Real tol) const;

 private:
  friend class PhysicalCover;  // assigns patches_
  std::size_t triangle_;
  std::array<std::size_t, 3> nodes_;
  std::array<std::size_t, 3> patches_{0, 0, 0};
  std::vector<Vec2> polygon_;
  TriangleWeights weights_;
  Real area_ = 0;
  Vec2 centroid_{0, 0};
  Mat2 secondMoment_ = Mat2::Zero();
};

}  // namespace capnmm
