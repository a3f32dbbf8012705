// SPDX-License-Identifier: MIT
#include "scene/CapillaryEngine.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "scene/scene.hpp"

namespace capnmm {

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

std::vector<BoundaryLoad> CapillaryEngine::loadsOf(const CapillaryResult& r, const Scene& scene,
                                                   Real ts) {
  std::vector<BoundaryLoad> loads;
  for (std::size_t b = 0; b < r.bodies.size(); ++b) {
    const Body& body = *scene.bodies()[b];
    const Vec2 centre = 0.5 * (body.bound().lo + body.bound().hi);
    for (const auto& [p, q] : r.bodies[b].wettedPieces) {
      // Outward normal of an anticlockwise piece: its direction turned clockwise.
      const Vec2 d = q - p;
      Vec2 n = perpRight(d).normalized();
      if (n.dot(0.5 * (p + q) - centre) < 0) n = -n;
      loads.push_back(boundaryLoadAt(body, 0.5 * (p + q), r.suction * d.norm() * n));
    }
  }
  for (const MeniscusResult& m : r.menisci) {
    // Tension pulls each contact line along the meniscus, into it (as the solver's forces).
    const Vec2 f1 = ts * perpRight(m.point1 - m.centre) / r.radius;
    const Vec2 f2 = ts * perpLeft(m.point2 - m.centre) / r.radius;
    loads.push_back(boundaryLoadAt(scene.body(m.body1), m.point1, f1));
    loads.push_back(boundaryLoadAt(scene.body(m.body2), m.point2, f2));
  }
  return loads;
}

void CapillaryEngine::update(const Scene& scene) {
  if (scene.bodies().empty())
    throw inputError("O.bodies: no bodies to put water on (got 0 bodies)");
  std::vector<CapillaryBody> bodies;
  bodies.reserve(scene.bodies().size());
  for (const auto& b : scene.bodies())
    bodies.push_back({ConvexPolygon(b->current(), "O.bodies[" + std::to_string(b->id) + "]"),
                      b->contactAngle, b->wall});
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
  loads_ = loadsOf(*result_, scene, options.surfaceTension);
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
