// SPDX-License-Identifier: MIT
// boundary_walk.hpp: arc-length parameter along a convex polygon's boundary (anticlockwise from
// vertex 0), and the vertices met when walking between two parameters.
#pragma once

#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// Arc-length bookkeeping for one polygon boundary.
class BoundaryWalk {
 public:
  explicit BoundaryWalk(const ConvexPolygon& shape);

  Real perimeter() const { return perimeter_; }
  const Vec2& vertex(std::size_t i) const { return shape_->vertex(i); }
  /// Parameter of vertex i [m].
  Real atVertex(std::size_t i) const { return cumulative_[i % cumulative_.size()]; }
  /// Parameter of point p lying on edge i [m].
  Real atEdgePoint(std::size_t i, const Vec2& p) const;
  /// Anticlockwise distance from parameter `from` to parameter `to`, in [0, perimeter).
  Real ccwDistance(Real from, Real to) const;
  /// Vertices strictly between `from` and `to`, walking clockwise from `from`.
  std::vector<std::size_t> verticesClockwise(Real from, Real to) const;

 private:
  const ConvexPolygon* shape_;
  std::vector<Real> cumulative_;
  Real perimeter_ = 0;
};

}  // namespace capnmm
