// SPDX-License-Identifier: MIT
#include "capillary/region_ops.hpp"

#include <algorithm>
#include <cmath>

namespace capnmm {

using namespace ClipperLib;

namespace {
constexpr Real kGridSteps = 1125899906842624.0;  // 2^50

IntPaths run(ClipType type, const IntPaths& subject, const IntPaths* clip) {
  Clipper c;
  c.AddPaths(subject, ptSubject, true);
  if (clip) c.AddPaths(*clip, ptClip, true);
  IntPaths out;
  c.Execute(type, out, pftNonZero, pftNonZero);
  return out;
}

void collect(const PolyNode& node, std::vector<IntRegion>& out) {
  for (const PolyNode* child : node.Childs) {
    // child is an outer boundary; its children are holes; their children outer again.
    IntRegion region{child->Contour, {}};
    for (const PolyNode* hole : child->Childs) {
      region.holes.push_back(hole->Contour);
      collect(*hole, out);
    }
    out.push_back(std::move(region));
  }
}
}  // namespace

IntegerFrame::IntegerFrame(const Aabb& extent) : origin_(extent.lo) {
  const Vec2 span = extent.hi - extent.lo;
  scale_ = kGridSteps / std::max({span.x(), span.y(), 1e-300});
}

IntPoint IntegerFrame::toInt(const Vec2& p) const {
  return IntPoint(static_cast<cInt>(std::llround((p.x() - origin_.x()) * scale_)),
                  static_cast<cInt>(std::llround((p.y() - origin_.y()) * scale_)));
}

Vec2 IntegerFrame::toReal(const IntPoint& p) const {
  return origin_ + Vec2(static_cast<Real>(p.X), static_cast<Real>(p.Y)) / scale_;
}

Path IntegerFrame::toPath(const Ring& ring) const {
  Path path;
  path.reserve(ring.size());
  for (const Vec2& p : ring) path.push_back(toInt(p));
  return path;
}

Ring IntegerFrame::toRing(const Path& path) const {
  Ring ring;
  ring.reserve(path.size());
  for (const IntPoint& p : path) ring.push_back(toReal(p));
  return ring;
}

Real IntegerFrame::area(const IntPaths& paths) const {
  // Shoelace in grid units about each path's first vertex, summed in long double.
  long double total = 0;
  for (const Path& path : paths) {
    if (path.size() < 3) continue;
    long double a = 0;
    const long double x0 = static_cast<long double>(path[0].X);
    const long double y0 = static_cast<long double>(path[0].Y);
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const long double ax = path[i].X - x0, ay = path[i].Y - y0;
      const long double bx = path[i + 1].X - x0, by = path[i + 1].Y - y0;
      a += ax * by - ay * bx;
    }
    total += 0.5L * a;
  }
  return static_cast<Real>(total / (static_cast<long double>(scale_) * scale_));
}

IntPaths unite(const IntPaths& a) { return run(ctUnion, a, nullptr); }
IntPaths unite(const IntPaths& a, const IntPaths& b) { return run(ctUnion, a, &b); }
IntPaths subtract(const IntPaths& a, const IntPaths& b) { return run(ctDifference, a, &b); }
IntPaths intersect(const IntPaths& a, const IntPaths& b) { return run(ctIntersection, a, &b); }

IntPaths IntRegion::paths() const {
  IntPaths out{outer};
  out.insert(out.end(), holes.begin(), holes.end());
  return out;
}

bool IntRegion::contains(const IntPoint& p) const {
  if (PointInPolygon(p, outer) != 1) return false;
  return std::none_of(holes.begin(), holes.end(),
                      [&](const Path& h) { return PointInPolygon(p, h) != 0; });
}

std::vector<IntRegion> regions(const IntPaths& paths) {
  Clipper c;
  c.AddPaths(paths, ptSubject, true);
  PolyTree tree;
  c.Execute(ctUnion, tree, pftNonZero, pftNonZero);
  std::vector<IntRegion> out;
  collect(tree, out);
  return out;
}

bool diskFits(const IntRegion& region, double radius) {
  ClipperOffset offset;
  offset.AddPaths(region.paths(), jtRound, etClosedPolygon);
  offset.ArcTolerance = std::max(1.0, radius * 1e-4);
  IntPaths shrunk;
  offset.Execute(shrunk, -radius);
  return !shrunk.empty();
}

}  // namespace capnmm
