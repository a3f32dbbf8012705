// SPDX-License-Identifier: MIT
#include "capillary/region_ops.hpp"

#include <algorithm>
#include <boost/polygon/point_data.hpp>
#include <boost/polygon/segment_data.hpp>
#include <boost/polygon/voronoi.hpp>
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

IntPaths closeGaps(const IntPaths& a, double units) {
  IntPaths grown, out;
  ClipperOffset grow;
  grow.AddPaths(a, jtMiter, etClosedPolygon);
  grow.Execute(grown, units);
  ClipperOffset shrink;
  shrink.AddPaths(grown, jtMiter, etClosedPolygon);
  shrink.Execute(out, -units);
  return out;
}

IntPaths thicken(const Path& line, double units) {
  IntPaths out;
  ClipperOffset offset;
  offset.AddPath(line, jtMiter, etOpenButt);
  offset.Execute(out, units);
  return out;
}

IntPaths offsetRound(const IntPaths& a, double delta, double sagitta) {
  IntPaths out;
  ClipperOffset offset(2.0, sagitta);
  offset.AddPaths(a, jtRound, etClosedPolygon);
  offset.Execute(out, delta);
  return out;
}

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

Aabb IntegerFrame::box(const IntPaths& paths) const {
  Aabb out{toReal(paths.front().front()), toReal(paths.front().front())};
  for (const Path& path : paths)
    for (const IntPoint& p : path) out.include(toReal(p));
  return out;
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

namespace {

using LocalPoint = boost::polygon::point_data<int>;
using LocalSegment = boost::polygon::segment_data<int>;

Real distanceToSegment(double x, double y, const LocalSegment& s) {
  const double ax = s.low().x(), ay = s.low().y(), bx = s.high().x(), by = s.high().y();
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - ax - t * ex, y - ay - t * ey);
}

}  // namespace

bool diskFits(const IntRegion& region, double radius) {
  // The largest disk inside a polygonal region is centred on a vertex of the Voronoi diagram
  // of its boundary segments. The diagram (Boost.Polygon) needs 32-bit coordinates: map the
  // region's box onto a 2^30 grid, and let Clipper make the mapped rings simple again.
  cInt x0 = region.outer[0].X, y0 = region.outer[0].Y, x1 = x0, y1 = y0;
  for (const IntPoint& p : region.outer)
    x0 = std::min(x0, p.X), y0 = std::min(y0, p.Y), x1 = std::max(x1, p.X), y1 = std::max(y1, p.Y);
  const double span = static_cast<double>(std::max<cInt>(std::max(x1 - x0, y1 - y0), 1));
  if (2 * radius > span) return false;  // wider than the region
  // Resolve r to about 1e-5 (exact predicates get slow on fine, nearly collinear input).
  const double toLocal = std::min({1.0, 1073741824.0 / span, 65536.0 / radius});
  IntPaths mapped;
  for (const Path& path : region.paths()) {
    Path m;
    for (const IntPoint& p : path)
      m.emplace_back(static_cast<cInt>(std::llround((p.X - x0) * toLocal)),
                     static_cast<cInt>(std::llround((p.Y - y0) * toLocal)));
    mapped.push_back(std::move(m));
  }
  mapped = unite(mapped);
  CleanPolygons(mapped, 2.0);
  std::vector<LocalSegment> segments;
  for (const Path& path : mapped)
    for (std::size_t i = 0; i < path.size(); ++i) {
      const IntPoint& a = path[i];
      const IntPoint& b = path[(i + 1) % path.size()];
      if (a.X == b.X && a.Y == b.Y) continue;
      segments.emplace_back(LocalPoint(static_cast<int>(a.X), static_cast<int>(a.Y)),
                            LocalPoint(static_cast<int>(b.X), static_cast<int>(b.Y)));
    }
  if (segments.size() < 3) return false;
  boost::polygon::voronoi_diagram<double> diagram;
  boost::polygon::construct_voronoi(segments.begin(), segments.end(), &diagram);
  const double need = radius * toLocal;
  for (const auto& vertex : diagram.vertices()) {
    const auto* cell = vertex.incident_edge()->cell();
    const LocalSegment& site = segments[cell->source_index()];
    double clearance;
    if (cell->contains_point()) {
      const LocalPoint& q =
          cell->source_category() == boost::polygon::SOURCE_CATEGORY_SEGMENT_START_POINT
              ? site.low()
              : site.high();
      clearance = std::hypot(vertex.x() - q.x(), vertex.y() - q.y());
    } else {
      clearance = distanceToSegment(vertex.x(), vertex.y(), site);
    }
    if (clearance < need) continue;
    const IntPoint centre(static_cast<cInt>(std::llround(vertex.x())),
                          static_cast<cInt>(std::llround(vertex.y())));
    int inside = 0;
    for (const Path& path : mapped) {
      const int in = PointInPolygon(centre, path);
      if (in == -1) {
        inside = 0;
        break;
      }
      if (in == 1) inside += Orientation(path) ? 1 : -1;
    }
    if (inside > 0) return true;
  }
  return false;
}

}  // namespace capnmm
