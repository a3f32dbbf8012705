// SPDX-License-Identifier: MIT
#include "scene/CapillaryEngine.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "scene/scene.hpp"

namespace capnmm {

namespace {

// Deepest a vertex of a body's current boundary may lie inside the boundary's convex hull, per
// the body's size (the hull's bounding-box diagonal) [-]. A deformed NMM grain is convex only to
// within its strains; the water is solved on the hull, whose faces lie within this of the
// grain's, and the loads go to the nearest points of the true boundary.
constexpr Real kMaxDent = 1e-2;

// The shape the capillary solver sees of a body: its current boundary, or that boundary's convex
// hull where the deformation has made it a little concave.
ConvexPolygon capillaryShape(const Body& b) {
  const std::string label = "O.bodies[" + std::to_string(b.id) + "]";
  const std::vector<Vec2>& boundary = b.current();
  const std::vector<Vec2> hull = convexHull(boundary);
  if (hull.size() == boundary.size()) return ConvexPolygon(boundary, label);
  const ConvexPolygon shape(hull, label);
  const Real size = (shape.aabb().hi - shape.aabb().lo).norm();
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const Real depth = -shape.signedDistance(boundary[i]);
    if (depth > kMaxDent * size)
      throw inputError(label, ": the boundary is not convex: vertex ", i, " lies ", depth,
                       " m inside its convex hull (", depth / size,
                       " of the body's size; the capillary solver takes the hull up to ",
                       kMaxDent, ")");
  }
  return shape;
}

}  // namespace

void CapillaryEngine::validate() const {
  const Real controls[] = {radius, suction, waterArea};
  int given = 0;
  for (Real c : controls) {
    if (!(c >= 0) || !std::isfinite(c))
      throw inputError("radius, suction, water_area: must be finite and >= 0 (got ", radius, " m, ",
                       suction, " Pa, ", waterArea, " m^2)");
    given += c > 0;
  }
  if (given != 1)
    throw inputError("radius, suction, water_area: exactly one must be > 0 (got radius ", radius,
                     " m, suction ", suction, " Pa, water_area ", waterArea, " m^2)");
  if (updatePeriod < 1) throw inputError("update_period: must be >= 1 (got ", updatePeriod, ")");
  if (!(relativeContactTolerance >= 0 && relativeContactTolerance < 1e-2))
    throw inputError("relative_contact_tolerance: must be in [0, 0.01) (got ",
                     relativeContactTolerance, ")");
}

std::vector<BoundaryLoad> CapillaryEngine::loadsOf(const CapillaryResult& r, const Scene& scene) {
  std::vector<BoundaryLoad> loads;
  loads.reserve(r.loads.size());
  for (const CapillaryLoad& l : r.loads)
    loads.push_back(boundaryLoadAt(scene.body(l.body), l.point, l.force));
  return loads;
}

void CapillaryEngine::update(const Scene& scene) {
  if (scene.bodies().empty())
    throw inputError("O.bodies: no bodies to put water on (got 0 bodies)");
  std::vector<CapillaryBody> bodies;
  bodies.reserve(scene.bodies().size());
  for (const auto& b : scene.bodies())
    bodies.push_back({capillaryShape(*b), b->contactAngle, b->wall});
  CapillaryOptions o = options;
  if (o.contactTolerance == 0 && relativeContactTolerance > 0) {
    std::vector<Real> sizes;
    for (const auto& b : scene.bodies()) sizes.push_back((b->bound().hi - b->bound().lo).norm());
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    o.contactTolerance = relativeContactTolerance * sizes[sizes.size() / 2];
  }
  const CapillarySolver solver(std::move(bodies), o);
  if (radius > 0)
    result_ = solver.solveRadius(radius);
  else if (suction > 0)
    result_ = solver.solveSuction(suction);
  else
    result_ = solver.solveWaterArea(waterArea,
                                    result_ ? std::optional<Real>(result_->radius) : guessRadius);
  if (waterArea == 0 && conserveWater) waterArea = result_->waterArea, radius = suction = 0;
  // Newton's third law holds for every water configuration (doc/theory.md §6).
  assert(result_->balance.relativeForce < 1e-8 && result_->balance.relativeTorque < 1e-8);
  loads_ = loadsOf(*result_, scene);
  lastUpdate_ = scene.iter;
  ++updates_;
}

void CapillaryEngine::restore(std::optional<CapillaryResult> result,
                              std::vector<BoundaryLoad> loads, long lastUpdate, long updates) {
  result_ = std::move(result);
  loads_ = std::move(loads);
  lastUpdate_ = lastUpdate;
  updates_ = updates;
}

void CapillaryEngine::action(Scene& scene) {
  validate();
  if (!result_ || scene.iter - lastUpdate_ >= updatePeriod) update(scene);
  for (const BoundaryLoad& l : loads_) applyBoundaryLoad(l, scene.body(l.body));
}

}  // namespace capnmm
