// SPDX-License-Identifier: MIT
#include "capillary/water_boundary.hpp"

#include <algorithm>
#include <cmath>

namespace capnmm {

namespace {

// The body whose boundary holds the edge (p, q), or -1.
int solidUnder(const Vec2& p, const Vec2& q, const std::vector<CapillaryBody>& bodies,
               const AabbGrid& bodyGrid, Real tolerance) {
  Aabb box{p, p};
  box.include(q);
  int best = -1;
  Real bestMiss = tolerance;
  const Vec2 mid = 0.5 * (p + q);
  for (int k : bodyGrid.query(box.inflated(tolerance))) {
    const ConvexPolygon& shape = bodies[static_cast<std::size_t>(k)].shape;
    const Real miss =
        std::max({std::abs(shape.signedDistance(p)), std::abs(shape.signedDistance(q)),
                  std::abs(shape.signedDistance(mid))});
    if (miss <= bestMiss) best = k, bestMiss = miss;
  }
  return best;
}

// Body vertices strictly inside the segment (p, q), in order from p: Clipper drops a vertex
// where the boundaries of two bodies continue each other in a straight line.
std::vector<Vec2> verticesOn(const Vec2& p, const Vec2& q, const std::vector<CapillaryBody>& bodies,
                             const AabbGrid& bodyGrid, Real tolerance) {
  Aabb box{p, p};
  box.include(q);
  const Vec2 d = q - p;
  const Real length2 = d.squaredNorm();
  std::vector<std::pair<Real, Vec2>> hits;
  for (int k : bodyGrid.query(box.inflated(tolerance)))
    for (const Vec2& v : bodies[static_cast<std::size_t>(k)].shape.vertices()) {
      const Real t = (v - p).dot(d) / length2;
      if (t <= 0 || t >= 1 || (p + t * d - v).norm() > tolerance) continue;
      hits.emplace_back(t, v);
    }
  std::sort(hits.begin(), hits.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> out;
  for (const auto& h : hits) out.push_back(h.second);
  return out;
}

void splitRing(Ring ring, bool outer, const std::vector<CapillaryBody>& bodies,
               const AabbGrid& bodyGrid, Real tolerance, WaterBoundary& out) {
  if (ring.size() < 3) return;
  // Water on the left: outer rings anticlockwise, holes clockwise.
  if ((signedArea(ring) > 0) != outer) std::reverse(ring.begin(), ring.end());
  // Only an edge with a vertex on a solid boundary can lie on one, or pass a body's vertex
  // (most vertices of a water ring are on its arcs).
  std::vector<char> onSolid(ring.size(), 0);
  for (std::size_t i = 0; i < ring.size(); ++i)
    for (int k : bodyGrid.query(Aabb{ring[i], ring[i]}.inflated(tolerance)))
      if (std::abs(bodies[static_cast<std::size_t>(k)].shape.signedDistance(ring[i])) <= tolerance)
        onSolid[i] = 1;
  // An edge along the faces of two bodies in line is split where one face ends.
  Ring fine;
  std::vector<int> solid;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    if (!onSolid[i] && !onSolid[(i + 1) % ring.size()]) {
      fine.push_back(p);
      solid.push_back(-1);
      continue;
    }
    int body = solidUnder(p, q, bodies, bodyGrid, tolerance);
    std::vector<Vec2> between;
    if (body < 0) between = verticesOn(p, q, bodies, bodyGrid, tolerance);
    fine.push_back(p);
    if (between.empty()) {
      solid.push_back(body);
      continue;
    }
    Vec2 from = p;
    for (const Vec2& v : between) {
      solid.push_back(solidUnder(from, v, bodies, bodyGrid, tolerance));
      fine.push_back(v);
      from = v;
    }
    solid.push_back(solidUnder(from, q, bodies, bodyGrid, tolerance));
  }
  ring = std::move(fine);
  const std::size_t n = ring.size();
  std::size_t first = n;
  for (std::size_t i = 0; i < n && first == n; ++i)
    if (solid[i] >= 0) first = i;
  if (first == n) {
    FreeChain loop;
    loop.points = ring;
    loop.points.push_back(ring.front());
    out.free.push_back(std::move(loop));
    return;
  }
  // Walk from a solid edge once round: solid edges are wetted pieces, runs of free edges chains.
  FreeChain chain;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t i = (first + step) % n;
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % n];
    if (solid[i] >= 0) {
      if (!chain.points.empty()) {
        chain.endBody = solid[i];
        out.free.push_back(std::move(chain));
        chain = FreeChain{};
      }
      out.wetted.push_back({solid[i], p, q});
      continue;
    }
    if (chain.points.empty()) {
      chain.startBody = solid[(i + n - 1) % n];
      chain.points.push_back(p);
    }
    chain.points.push_back(q);
  }
  if (!chain.points.empty()) {
    chain.endBody = solid[first];
    out.free.push_back(std::move(chain));
  }
}

}  // namespace

WaterBoundary splitWaterBoundary(const std::vector<IntRegion>& water, const IntegerFrame& frame,
                                 const std::vector<CapillaryBody>& bodies, const AabbGrid& bodyGrid,
                                 Real tolerance) {
  WaterBoundary out;
  for (const IntRegion& region : water) {
    splitRing(frame.toRing(region.outer), true, bodies, bodyGrid, tolerance, out);
    for (const auto& hole : region.holes)
      splitRing(frame.toRing(hole), false, bodies, bodyGrid, tolerance, out);
  }
  return out;
}

}  // namespace capnmm
