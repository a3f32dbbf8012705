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
  /// Boundary pieces between parameters walking anticlockwise: calls visit(edge, p, q).
  template <class Visit>
  void forPiecesCcw(Real from, Real length, Visit visit) const;
  /// Point at parameter s.
  Vec2 pointAt(Real s) const;
  /// Edge containing parameter s.
  std::size_t edgeAt(Real s) const;

 private:
  const ConvexPolygon* shape_;
  std::vector<Real> cumulative_;
  Real perimeter_ = 0;
};

template <class Visit>
void BoundaryWalk::forPiecesCcw(Real from, Real length, Visit visit) const {
  Real s = from, left = length;
  std::size_t edge = edgeAt(s);
  const std::size_t n = cumulative_.size();
  while (left > 0) {
    const Real edgeEnd = (edge + 1 == n) ? perimeter_ : cumulative_[edge + 1];
    Real local = s - cumulative_[edge];
    if (local < 0) local += perimeter_;
    const Real edgeLength = edgeEnd - cumulative_[edge];
    const Real take = std::min(left, edgeLength - local);
    const Vec2 a = shape_->vertex(edge), b = shape_->vertex(edge + 1);
    const Vec2 dir = (b - a) / edgeLength;
    if (take > 0) visit(edge, a + local * dir, a + (local + take) * dir);
    left -= take;
    s = edgeEnd;
    edge = (edge + 1) % n;
    if (edge == 0) s = 0;
  }
}

}  // namespace capnmm
