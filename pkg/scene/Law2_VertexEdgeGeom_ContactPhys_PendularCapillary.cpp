// SPDX-License-Identifier: MIT
#include "scene/Law2_VertexEdgeGeom_ContactPhys_PendularCapillary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "geometry/convex_polygon.hpp"
#include "scene/boundary_load.hpp"
#include "scene/scene.hpp"

namespace capnmm {

namespace {

// Two bodies touch when their gap is below this fraction of their radii: round-off of placed
// vertices (e.g. a rigid body's vertices rebuilt from its centroid) must not keep a bridge from
// forming between bodies that touch exactly [-].
constexpr Real kTouchTolerance = 1e-12;

// The load point where the ray from c along d (c inside the ring) leaves it: the edge with the
// nearest crossing ahead, and the crossing's parameter along it.
BoundaryLoad rayExit(const Body& body, const Vec2& c, const Vec2& d, const Vec2& force) {
  const std::vector<Vec2>& x = body.current();
  BoundaryLoad load;
  load.body = body.id;
  load.force = force;
  Real best = std::numeric_limits<Real>::infinity();
  for (std::size_t e = 0; e < x.size(); ++e) {
    const Vec2 a = x[e], edge = x[(e + 1) % x.size()] - a;
    const Real denom = cross(d, edge);
    if (denom == 0) continue;
    const Real s = cross(a - c, edge) / denom, t = cross(a - c, d) / denom;
    if (s > 0 && t >= 0 && t <= 1 && s < best) best = s, load.edge = e, load.t = t;
  }
  return load;
}

Vec2 loadPoint(const Body& body, const BoundaryLoad& load) {
  const std::vector<Vec2>& x = body.current();
  return (1 - load.t) * x[load.edge] + load.t * x[(load.edge + 1) % x.size()];
}

bool wettable(const Body& b) { return !b.wall && b.contactAngle < kPi / 2; }

}  // namespace

void Law2_VertexEdgeGeom_ContactPhys_PendularCapillary::validate() const {
  if (!(suction > 0) || !std::isfinite(suction))
    throw inputError("suction: must be a finite number > 0 (got ", suction, " Pa)");
  if (!(surfaceTension > 0) || !std::isfinite(surfaceTension))
    throw inputError("surface_tension: must be a finite number > 0 (got ", surfaceTension, " N/m)");
}

Real Law2_VertexEdgeGeom_ContactPhys_PendularCapillary::separation(const std::vector<Vec2>& a,
                                                                   const std::vector<Vec2>& b) {
  Real g = std::numeric_limits<Real>::infinity();
  for (const Vec2& p : a) {
    const Real d = distanceToRing(b, p);
    g = std::min(g, insideRing(b, p) ? -d : d);
  }
  for (const Vec2& p : b) {
    const Real d = distanceToRing(a, p);
    g = std::min(g, insideRing(a, p) ? -d : d);
  }
  return g;
}

void Law2_VertexEdgeGeom_ContactPhys_PendularCapillary::applyBridges(
    Scene& scene, const std::vector<std::pair<int, int>>& pairs) {
  validate();
  const Real r = meniscusRadius();
  std::set<std::pair<int, int>> kept;
  bridges_.clear();
  for (const auto& [i, j] : pairs) {
    Body& a = scene.body(i);
    Body& b = scene.body(j);
    if (!wettable(a) || !wettable(b)) continue;
    PendularBridge br;
    br.radius1 = std::sqrt(std::abs(signedArea(a.current())) / kPi);
    br.radius2 = std::sqrt(std::abs(signedArea(b.current())) / kPi);
    const Real touch = kTouchTolerance * (br.radius1 + br.radius2);
    const bool held = pairs_.count({i, j}) > 0;
    // Boxes apart (beyond round-off): the gap is positive, no bridge can form.
    if (!held && !a.bound().inflated(touch).overlaps(b.bound())) continue;
    const Real gap = separation(a.current(), b.current());
    if (!held && gap > touch) continue;
    br.body1 = i, br.body2 = j, br.gap = gap;
    const PendularBridgeForce f = pendularBridge(br.radius1, br.radius2, a.contactAngle,
                                                 b.contactAngle, gap, r, surfaceTension);
    if (!f.valid) continue;  // past the rupture gap: the bridge breaks (or never forms)
    br.force = f.force, br.ruptureGap = f.ruptureGap;
    br.filling1 = f.filling1, br.filling2 = f.filling2;
    const Vec2 c1 = ringCentroid(a.current()), c2 = ringCentroid(b.current());
    if (c1 == c2) continue;  // no line of centres
    br.normal = (c2 - c1).normalized();
    br.forceOnBody1 = br.force * br.normal;
    const BoundaryLoad l1 = rayExit(a, c1, br.normal, br.forceOnBody1);
    const BoundaryLoad l2 = rayExit(b, c2, -br.normal, -br.forceOnBody1);
    br.point1 = loadPoint(a, l1), br.point2 = loadPoint(b, l2);
    kept.insert({i, j});
    applyBoundaryLoad(l1, a);
    applyBoundaryLoad(l2, b);
    bridges_.push_back(br);
  }
  pairs_ = std::move(kept);
}

}  // namespace capnmm
