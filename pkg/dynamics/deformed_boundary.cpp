// SPDX-License-Identifier: MIT
#include "dynamics/deformed_boundary.hpp"

namespace capnmm {

DeformedBoundary::DeformedBoundary(const PhysicalCover& cover, const ConvexPolygon& reference)
    : reference_(reference.vertices()) {
  weights_.reserve(reference_.size());
  for (const Vec2& X : reference_) weights_.push_back(pointWeights(cover, X));
}

std::vector<Vec2> DeformedBoundary::current(const Eigen::VectorXd& u) const {
  std::vector<Vec2> out(reference_.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = reference_[i] + displacementAt(weights_[i], u);
  return out;
}

std::vector<Vec2> deformedBoundary(const PhysicalCover& cover, const ConvexPolygon& reference,
                                   const GrainState& s) {
  return DeformedBoundary(cover, reference).current(s.u);
}

}  // namespace capnmm
