// SPDX-License-Identifier: MIT
// convex_polygon.hpp: a validated convex polygon (anticlockwise vertices) and its measures.
#pragma once

#include <string>
#include <vector>

#include "core/math.hpp"

namespace capnmm {

/// Axis-aligned bounding box.
struct Aabb {
  Vec2 lo{0, 0}, hi{0, 0};
  bool overlaps(const Aabb& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  Aabb inflated(Real d) const { return {lo - Vec2(d, d), hi + Vec2(d, d)}; }
  /// Grows the box to contain p.
  void include(const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  /// Grows the box to contain b.
  void include(const Aabb& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  /// True if b lies inside this box (boundaries may touch).
  bool contains(const Aabb& b) const {
    return lo.x() <= b.lo.x() && lo.y() <= b.lo.y() && b.hi.x() <= hi.x() && b.hi.y() <= hi.y();
  }
  /// Squared distance from p to the box (0 inside) [m^2].
  Real squaredDistance(const Vec2& p) const {
    const Vec2 out = (lo - p).cwiseMax(p - hi).cwiseMax(Vec2(0, 0));
    return out.squaredNorm();
  }
  /// The box of segment ab.
  static Aabb ofSegment(const Vec2& a, const Vec2& b) { return {a.cwiseMin(b), a.cwiseMax(b)}; }
};

/// Convex polygon with anticlockwise, distinct, strictly convex vertices [m].
class ConvexPolygon {
 public:
  /// Validates and normalises `vertices`; throws InputError naming `label` on bad input.
  /// Accepts either orientation, drops repeated and collinear vertices.
  ConvexPolygon(std::vector<Vec2> vertices, const std::string& label);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  const Vec2& vertex(std::size_t i) const { return vertices_[i % vertices_.size()]; }
  /// Outward unit normal of edge i (from vertex i to vertex i+1).
  const Vec2& normal(std::size_t i) const { return normals_[i % normals_.size()]; }

  Real area() const { return area_; }            ///< [m^2]
  Real perimeter() const { return perimeter_; }  ///< [m]
  const Vec2& centroid() const { return centroid_; }
  const Aabb& aabb() const { return aabb_; }

  /// True if p is strictly inside, farther than tol from the boundary.
  bool containsStrictly(const Vec2& p, Real tol) const;
  /// Signed distance: negative inside, positive outside (exact Euclidean outside).
  Real signedDistance(const Vec2& p) const;
  /// Closest boundary point to p.
  Vec2 closestBoundaryPoint(const Vec2& p) const;

 private:
  std::vector<Vec2> vertices_;
  std::vector<Vec2> normals_;
  Real area_ = 0, perimeter_ = 0;
  Vec2 centroid_{0, 0};
  Aabb aabb_;
};

/// Area of the intersection of two convex polygons (Sutherland-Hodgman clip) [m^2].
Real intersectionArea(const ConvexPolygon& a, const ConvexPolygon& b);

/// Signed area of a closed polyline (positive when anticlockwise) [m^2].
Real signedArea(const std::vector<Vec2>& ring);

/// Area centroid of a closed polyline of non-zero area (either orientation) [m].
Vec2 ringCentroid(const std::vector<Vec2>& ring);

/// The convex hull of points: its vertices anticlockwise, none collinear with its neighbours
/// (Andrew's monotone chain).
std::vector<Vec2> convexHull(std::vector<Vec2> points);

/// True if p lies inside the closed polyline (crossing-number rule).
bool insideRing(const std::vector<Vec2>& ring, const Vec2& p);

/// Distance from p to the nearest edge of the closed polyline [m].
Real distanceToRing(const std::vector<Vec2>& ring, const Vec2& p);

/// Maximum Feret diameter of a convex ring: its largest caliper width, the longest distance
/// between two vertices [m].
Real feretMax(const std::vector<Vec2>& ring);

/// Minimum Feret diameter of a convex ring (either orientation): its smallest caliper width, the
/// narrowest slot it passes through. A convex polygon's narrowest caliper lies flush with an edge,
/// so this is the least, over edges, of the farthest vertex's distance from the edge's line [m].
Real feretMin(const std::vector<Vec2>& ring);

}  // namespace capnmm
