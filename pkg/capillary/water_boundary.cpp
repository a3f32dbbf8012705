// SPDX-License-Identifier: MIT
#include "capillary/water_boundary.hpp"

#include <algorithm>
#include <cmath>

namespace capnmm {

namespace {

// The body whose boundary holds the edge (p, q) of a ring with the water on its left, or -1:
// of the bodies within `tolerance` of it, the nearest one on its right (the solid side), else
// the nearest one (an edge too short to have a direction). Where two bodies touch, both are
// within the tolerance of an edge along their contact, and the side decides, not round-off.
int solidUnder(const Vec2& p, const Vec2& q, const std::vector<CapillaryBody>& bodies,
               const AabbGrid& bodyGrid, Real tolerance) {
  Aabb box{p, p};
  box.include(q);
  int onRight = -1, nearest = -1;
  Real rightMiss = tolerance, nearestMiss = tolerance;
  const Vec2 mid = 0.5 * (p + q);
  for (int k : bodyGrid.query(box.inflated(tolerance))) {
    const ConvexPolygon& shape = bodies[static_cast<std::size_t>(k)].shape;
    const Real miss =
        std::max({std::abs(shape.signedDistance(p)), std::abs(shape.signedDistance(q)),
                  std::abs(shape.signedDistance(mid))});
    if (miss <= nearestMiss) nearest = k, nearestMiss = miss;
    if (cross(q - p, shape.centroid() - p) < 0 && miss <= rightMiss) onRight = k, rightMiss = miss;
  }
  return onRight >= 0 ? onRight : nearest;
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
  // onBody: the nearest body within the tolerance of each vertex, or -1.
  std::vector<int> onBody(ring.size(), -1);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    Real nearest = tolerance;
    for (int k : bodyGrid.query(Aabb{ring[i], ring[i]}.inflated(tolerance))) {
      const Real miss = std::abs(bodies[static_cast<std::size_t>(k)].shape.signedDistance(ring[i]));
      if (miss <= nearest) nearest = miss, onBody[i] = k;
    }
  }
  // An edge along the faces of two bodies in line is split where one face ends.
  Ring fine;
  std::vector<int> solid, fineOnBody;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    fine.push_back(p);
    fineOnBody.push_back(onBody[i]);
    if (onBody[i] < 0 && onBody[(i + 1) % ring.size()] < 0) {
      solid.push_back(-1);
      continue;
    }
    int body = solidUnder(p, q, bodies, bodyGrid, tolerance);
    std::vector<Vec2> between;
    if (body < 0) between = verticesOn(p, q, bodies, bodyGrid, tolerance);
    if (between.empty()) {
      solid.push_back(body);
      continue;
    }
    Vec2 from = p;
    for (const Vec2& v : between) {
      solid.push_back(solidUnder(from, v, bodies, bodyGrid, tolerance));
      fine.push_back(v);
      fineOnBody.push_back(-1);  // between solid edges
      from = v;
    }
    solid.push_back(solidUnder(from, q, bodies, bodyGrid, tolerance));
  }
  // A vertex on a body between two free edges: the free boundary touches the body at one point
  // (two menisci that end at one corner of it). The chains end there, as at any contact: an
  // edge of no length on the body marks it, whether or not Clipper kept a doubled vertex.
  ring.clear();
  std::vector<int> labels;
  for (std::size_t k = 0, m = fine.size(); k < m; ++k) {
    ring.push_back(fine[k]);
    if (fineOnBody[k] >= 0 && solid[k] < 0 && solid[(k + m - 1) % m] < 0) {
      labels.push_back(fineOnBody[k]);
      ring.push_back(fine[k]);
    }
    labels.push_back(solid[k]);
  }
  solid = std::move(labels);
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
