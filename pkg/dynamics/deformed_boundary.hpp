// SPDX-License-Identifier: MIT
// deformed_boundary.hpp: DeformedBoundary, the current polygon of a deformable NMM grain: each
// reference vertex X_i moves with the cover's displacement, x_i = X_i + u(X_i). 2D, SI.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cover/physical_cover.hpp"
#include "dynamics/point_weights.hpp"
#include "geometry/convex_polygon.hpp"
#include "integrator/grain_state.hpp"

namespace capnmm {

/// DeformedBoundary: the weights of a grain's reference vertices, computed once.
class DeformedBoundary {
 public:
  /// `reference`: the undeformed grain the cover was cut from. Throws std::out_of_range if a
  /// vertex is not in the cover.
  DeformedBoundary(const PhysicalCover& cover, const ConvexPolygon& reference);

  std::size_t size() const { return reference_.size(); }
  const std::vector<Vec2>& reference() const { return reference_; }  ///< X_i [m]
  const PointWeights& vertexWeights(std::size_t i) const { return weights_[i]; }
  /// x_i = X_i + sum_k w_k(X_i) u_k, anticlockwise as the reference [m].
  std::vector<Vec2> current(const Eigen::VectorXd& u) const;

 private:
  std::vector<Vec2> reference_;
  std::vector<PointWeights> weights_;
};

/// The deformed boundary polygon of a grain in state `s` [m].
std::vector<Vec2> deformedBoundary(const PhysicalCover& cover, const ConvexPolygon& reference,
                                   const GrainState& s);

}  // namespace capnmm
