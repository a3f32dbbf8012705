// SPDX-License-Identifier: MIT
#include "capillary/centre_trajectory.hpp"

#include <algorithm>

namespace capnmm {

namespace {

Aabb segmentBox(const Vec2& a, const Vec2& b) { return {a.cwiseMin(b), a.cwiseMax(b)}; }

// Bounding box of an anticlockwise arc: its ends plus the axis extremes it passes.
Aabb arcBox(const Arc& arc) {
  const Vec2 p0 = arc.pointAt(arc.start), p1 = arc.pointAt(arc.start + arc.sweep);
  Aabb box = segmentBox(p0, p1);
  for (int k = 0; k < 4; ++k) {
    const Real angle = k * kPi / 2;
    if (arc.containsAngle(angle, 0)) {
      const Vec2 p = arc.pointAt(angle);
      box.include(p);
    }
  }
  return box;
}

Real polarAngle(const Vec2& v) { return std::atan2(v.y(), v.x()); }

void intersectPieces(const CtPiece& p, const CtPiece& q, Real tol, std::vector<Vec2>& out) {
  if (!p.isArc && !q.isArc) {
    out = intersectSegments(p.a, p.b, q.a, q.b, tol);
  } else if (!p.isArc) {
    out = intersectSegmentArc(p.a, p.b, q.arc, tol);
  } else if (!q.isArc) {
    out = intersectSegmentArc(q.a, q.b, p.arc, tol);
  } else {
    out = intersectArcs(p.arc, q.arc, tol);
  }
}

}  // namespace

std::vector<CtPiece> centreTrajectory(const ConvexPolygon& shape, Real radius, Real theta,
                                      CtVariant variant) {
  const Real turn = static_cast<int>(variant) * theta;
  const std::size_t n = shape.size();
  std::vector<Vec2> rotatedNormal(n);
  for (std::size_t i = 0; i < n; ++i) rotatedNormal[i] = rotate(shape.normal(i), turn);
  std::vector<CtPiece> ct;
  ct.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    CtPiece seg;
    seg.index = static_cast<int>(i);
    seg.shift = radius * rotatedNormal[i];
    seg.a = shape.vertex(i) + seg.shift;
    seg.b = shape.vertex(i + 1) + seg.shift;
    seg.box = segmentBox(seg.a, seg.b);
    ct.push_back(seg);

    CtPiece corner;
    corner.isArc = true;
    corner.index = static_cast<int>((i + 1) % n);
    const Real from = polarAngle(rotatedNormal[i]);
    const Real to = polarAngle(rotatedNormal[(i + 1) % n]);
    corner.arc = Arc{shape.vertex(i + 1), radius, from, wrapTwoPi(to - from)};
    corner.box = arcBox(corner.arc);
    ct.push_back(corner);
  }
  return ct;
}

Aabb boundingBox(const std::vector<CtPiece>& ct) {
  Aabb box = ct.front().box;
  for (const auto& p : ct) box.include(p.box);
  return box;
}

std::vector<CtCrossing> crossings(const std::vector<CtPiece>& first,
                                  const std::vector<CtPiece>& second, Real lengthTol) {
  std::vector<CtCrossing> out;
  const Aabb secondBox = boundingBox(second).inflated(lengthTol);
  const Aabb firstBox = boundingBox(first).inflated(lengthTol);
  std::vector<int> nearSecond;
  for (int j = 0; j < static_cast<int>(second.size()); ++j)
    if (second[static_cast<std::size_t>(j)].box.overlaps(firstBox)) nearSecond.push_back(j);
  std::vector<Vec2> points;
  const Real paramTol = 1e-9;
  for (int i = 0; i < static_cast<int>(first.size()); ++i) {
    const CtPiece& p = first[static_cast<std::size_t>(i)];
    if (!p.box.overlaps(secondBox)) continue;
    const Aabb pBox = p.box.inflated(lengthTol);
    for (int j : nearSecond) {
      const CtPiece& q = second[static_cast<std::size_t>(j)];
      if (!q.box.overlaps(pBox)) continue;
      intersectPieces(p, q, paramTol, points);
      for (const Vec2& o : points) {
        const bool duplicate = std::any_of(out.begin(), out.end(), [&](const CtCrossing& c) {
          return (c.centre - o).norm() <= lengthTol;
        });
        if (!duplicate) out.push_back({o, p.contactPoint(o), q.contactPoint(o), i, j});
      }
    }
  }
  return out;
}

}  // namespace capnmm
