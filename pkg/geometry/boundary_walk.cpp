// SPDX-License-Identifier: MIT
#include "geometry/boundary_walk.hpp"

#include <algorithm>

namespace capnmm {

BoundaryWalk::BoundaryWalk(const ConvexPolygon& shape) : shape_(&shape) {
  cumulative_.reserve(shape.size());
  for (std::size_t i = 0; i < shape.size(); ++i) {
    cumulative_.push_back(perimeter_);
    perimeter_ += (shape.vertex(i + 1) - shape.vertex(i)).norm();
  }
}

Real BoundaryWalk::atEdgePoint(std::size_t i, const Vec2& p) const {
  const Vec2 a = shape_->vertex(i), b = shape_->vertex(i + 1);
  const Real len = (b - a).norm();
  const Real t = std::clamp((p - a).dot(b - a) / len, Real(0), len);
  return std::fmod(atVertex(i) + t, perimeter_);
}

Real BoundaryWalk::ccwDistance(Real from, Real to) const {
  Real d = std::fmod(to - from, perimeter_);
  if (d < 0) d += perimeter_;
  return d;
}

std::vector<std::size_t> BoundaryWalk::verticesClockwise(Real from, Real to) const {
  const Real total = ccwDistance(to, from);
  std::vector<std::pair<Real, std::size_t>> hits;
  for (std::size_t k = 0; k < cumulative_.size(); ++k) {
    const Real d = ccwDistance(cumulative_[k], from);
    if (d > 0 && d < total) hits.emplace_back(d, k);
  }
  std::sort(hits.begin(), hits.end());
  std::vector<std::size_t> out;
  out.reserve(hits.size());
  for (const auto& h : hits) out.push_back(h.second);
  return out;
}

}  // namespace capnmm
