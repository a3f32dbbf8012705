// SPDX-License-Identifier: MIT
#include "geometry/convex_polygon.hpp"

#include <algorithm>
#include <limits>

#include "core/errors.hpp"
#include "geometry/polygon_clip.hpp"

namespace capnmm {

Real signedArea(const std::vector<Vec2>& ring) {
  // About the first vertex: the terms are of the ring's size, not of its distance from the
  // origin, and cancel no digits far from it.
  Real a = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 1; i + 1 < n; ++i) a += cross(ring[i] - ring[0], ring[i + 1] - ring[0]);
  return 0.5 * a;
}

Vec2 ringCentroid(const std::vector<Vec2>& ring) {
  Vec2 c(0, 0);
  Real twiceArea = 0;
  for (std::size_t k = 1, n = ring.size(); k + 1 < n; ++k) {
    const Vec2 a = ring[k] - ring[0], b = ring[k + 1] - ring[0];
    const Real w = cross(a, b);
    c += (a + b) * w;
    twiceArea += w;
  }
  return ring[0] + c / (3 * twiceArea);
}

std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  // Lower chain left to right, then upper chain right to left; a left turn keeps a vertex.
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

bool insideRing(const std::vector<Vec2>& ring, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

Real distanceToRing(const std::vector<Vec2>& ring, const Vec2& p) {
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 e = ring[i] - ring[j];
    const Real t = std::clamp((p - ring[j]).dot(e) / e.squaredNorm(), Real(0), Real(1));
    best = std::min(best, (ring[j] + t * e - p).squaredNorm());
  }
  return std::sqrt(best);
}

Real feretMax(const std::vector<Vec2>& ring) {
  Real best = 0;
  for (std::size_t i = 0; i < ring.size(); ++i)
    for (std::size_t j = i + 1; j < ring.size(); ++j)
      best = std::max(best, (ring[j] - ring[i]).squaredNorm());
  return std::sqrt(best);
}

Real feretMin(const std::vector<Vec2>& ring) {
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 e = ring[(i + 1) % n] - ring[i];
    Real width = 0;
    for (const Vec2& p : ring) width = std::max(width, std::abs(cross(e, p - ring[i])));
    best = std::min(best, width / e.norm());
  }
  return best;
}

namespace {

// Largest coordinate a polygon may have [m]: far above any soil, far below where a length
// squared overflows.
constexpr Real kLargestCoordinate = 1e100;

// Diagonal of the bounding box: the length scale for relative tolerances.
Real lengthScale(const std::vector<Vec2>& v) {
  Vec2 lo = v[0], hi = v[0];
  for (const auto& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

// Removes repeated points and vertices collinear with their neighbours (relative tolerance).
std::vector<Vec2> simplified(std::vector<Vec2> v, Real tol) {
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const std::size_t n = v.size();
      const Vec2& a = v[(i + n - 1) % n];
      const Vec2& b = v[i];
      const Vec2& c = v[(i + 1) % n];
      const bool repeated = (b - a).norm() <= tol;
      const bool collinear =
          std::abs(cross(b - a, c - b)) <= tol * (c - a).norm() && (b - a).dot(c - b) > 0;
      if (repeated || collinear) {
        v.erase(v.begin() + static_cast<long>(i));
        changed = true;
        break;
      }
    }
  }
  return v;
}

bool segmentsProperlyCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Real d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const Real d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// Most vertices for which a refused polygon is searched for crossing edges (all pairs), to say
// that it is not simple rather than only not convex [-].
constexpr std::size_t kMostVerticesSearched = 1000;

// Throws "not simple" if two edges of the (raw) polygon cross; searched only for refused
// polygons of at most kMostVerticesSearched vertices.
void refuseIfCrossing(const std::vector<Vec2>& v, const std::string& label) {
  if (v.size() > kMostVerticesSearched) return;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 2; j < v.size(); ++j) {
      if (i == 0 && j + 1 == v.size()) continue;
      if (segmentsProperlyCross(v[i], v[i + 1], v[j], v[(j + 1) % v.size()]))
        throw inputError(label, ": polygon is not simple (edge ", i, " crosses edge ", j, ")");
    }
}

}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<Vec2> v, const std::string& label) {
  if (v.size() < 3)
    throw inputError(label, ": a polygon needs at least 3 vertices (got ", v.size(), ")");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y()))
      throw inputError(label, ": vertex ", i, " has a non-finite coordinate (", v[i].x(), ", ",
                       v[i].y(), ")");
    // Squares of lengths (areas, distances) must not overflow.
    if (std::abs(v[i].x()) > kLargestCoordinate || std::abs(v[i].y()) > kLargestCoordinate)
      throw inputError(label, ": vertex ", i, " lies too far out (", v[i].x(), ", ", v[i].y(),
                       ") m; coordinates must be within +-", kLargestCoordinate, " m");
  }
  const Real scale = lengthScale(v);
  if (!(scale > 0)) throw inputError(label, ": all vertices coincide");
  const Real tol = 1e-12 * scale;
  const std::vector<Vec2> given = v;
  if (signedArea(v) < 0) std::reverse(v.begin(), v.end());
  v = simplified(std::move(v), tol);
  if (v.size() < 3) throw inputError(label, ": polygon has fewer than 3 distinct vertices");
  const Real a = signedArea(v);
  if (!(a > 1e-12 * scale * scale)) {
    refuseIfCrossing(given, label);
    throw inputError(label, ": polygon has zero area (", a, " m^2)");
  }
  // Every turn to the left, and once round in all: convex and simple (a star polygon turns left
  // at every vertex too, but winds twice or more). Linear in the vertices.
  Real turning = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2 e1 = v[(i + 1) % n] - v[i], e2 = v[(i + 2) % n] - v[(i + 1) % n];
    if (cross(e1, e2) <= 0) {
      refuseIfCrossing(given, label);
      throw inputError(label, ": polygon is not convex at vertex ", (i + 1) % n, " (",
                       v[(i + 1) % n].x(), ", ", v[(i + 1) % n].y(), ")");
    }
    turning += std::atan2(cross(e1, e2), e1.dot(e2));
  }
  if (turning > 3 * kPi)
    throw inputError(label, ": polygon is not simple (its boundary winds ",
                     std::lround(turning / (2 * kPi)), " times round)");
  vertices_ = std::move(v);
  const std::size_t n = vertices_.size();
  area_ = signedArea(vertices_);
  centroid_ = ringCentroid(vertices_);
  aabb_ = {vertices_[0], vertices_[0]};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = vertices_[i];
    const Vec2 e = vertices_[(i + 1) % n] - p;
    perimeter_ += e.norm();
    normals_.push_back(perpRight(e).normalized());
    aabb_.include(p);
  }
}

bool ConvexPolygon::containsStrictly(const Vec2& p, Real tol) const {
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    if (normals_[i].dot(p - vertices_[i]) > -tol) return false;
  return true;
}

Vec2 ConvexPolygon::closestBoundaryPoint(const Vec2& p) const {
  Real best = std::numeric_limits<Real>::infinity();
  Vec2 bestPoint = vertices_[0];
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2 e = vertices_[(i + 1) % n] - a;
    const Real t = std::clamp((p - a).dot(e) / e.squaredNorm(), Real(0), Real(1));
    const Vec2 q = a + t * e;
    const Real d = (p - q).squaredNorm();
    if (d < best) best = d, bestPoint = q;
  }
  return bestPoint;
}

Real ConvexPolygon::signedDistance(const Vec2& p) const {
  Real maxPlane = -std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    maxPlane = std::max(maxPlane, normals_[i].dot(p - vertices_[i]));
  if (maxPlane <= 0) return maxPlane;
  return (p - closestBoundaryPoint(p)).norm();
}

Real intersectionArea(const ConvexPolygon& a, const ConvexPolygon& b) {
  if (!a.aabb().overlaps(b.aabb())) return 0;
  const std::vector<Vec2> common = clipConvexRing(a.vertices(), b, 0);
  return common.size() >= 3 ? std::abs(signedArea(common)) : 0;
}

}  // namespace capnmm
