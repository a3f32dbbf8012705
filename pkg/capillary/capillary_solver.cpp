// SPDX-License-Identifier: MIT
#include "capillary/capillary_solver.hpp"

#include <algorithm>

#include "capillary/root_finder.hpp"
#include "capillary/water_model.hpp"
#include "core/errors.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

namespace {

bool finitePositive(Real x) { return std::isfinite(x) && x > 0; }

void validateOptions(const CapillaryOptions& o) {
  if (!finitePositive(o.surfaceTension))
    throw inputError("surface_tension: must be a finite positive number (got ", o.surfaceTension,
                     ")");
  if (o.poreArea && !finitePositive(*o.poreArea))
    throw inputError("pore_area: must be a finite positive number (got ", *o.poreArea, ")");
  if (!(o.maxOverlap >= 0 && o.maxOverlap < 1))
    throw inputError("max_overlap: must be in [0, 1) (got ", o.maxOverlap, ")");
  if (!(o.arcAngleStep > 0 && o.arcAngleStep <= 0.5))
    throw inputError("arc_angle_step: must be in (0, 0.5] rad (got ", o.arcAngleStep, ")");
  if (!(o.rootTolerance > 0 && o.rootTolerance < 1e-2))
    throw inputError("root_tolerance: must be in (0, 0.01) (got ", o.rootTolerance, ")");
  if (o.domain) ConvexPolygon(*o.domain, "domain").area();
}

void validateBodies(const std::vector<CapillaryBody>& bodies, Real maxOverlap) {
  if (bodies.empty()) throw inputError("bodies: at least one body is needed");
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Real theta = bodies[i].contactAngle;
    if (!(theta >= 0 && theta <= kPi))
      throw inputError("bodies[", i, "].contact_angle: must be in [0, 180] degrees (got ",
                       theta * 180 / kPi, ")");
    boxes.push_back(bodies[i].shape.aabb());
  }
  const AabbGrid grid(boxes, suggestedCellSize(boxes, 0));
  for (auto [i, j] : grid.overlappingPairs()) {
    const auto& a = bodies[static_cast<std::size_t>(i)].shape;
    const auto& b = bodies[static_cast<std::size_t>(j)].shape;
    const Real overlap = intersectionArea(a, b);
    const Real smaller = std::min(a.area(), b.area());
    if (overlap > maxOverlap * smaller)
      throw inputError("bodies[", i, "] and bodies[", j, "]: overlap by ", overlap, " m^2 (",
                       100 * overlap / smaller, " % of the smaller body; max_overlap allows ",
                       100 * maxOverlap, " %)");
  }
}

}  // namespace

CapillarySolver::CapillarySolver(std::vector<CapillaryBody> bodies, CapillaryOptions options)
    : bodies_(std::move(bodies)), options_(std::move(options)) {
  validateOptions(options_);
  if (options_.domain) options_.domain = ConvexPolygon(*options_.domain, "domain").vertices();
  validateBodies(bodies_, options_.maxOverlap);
  model_ = std::make_shared<const WaterModel>(bodies_, options_);
}

std::optional<Real> CapillarySolver::poreArea() const { return model_->poreArea(); }

CapillaryResult CapillarySolver::solveRadius(Real radius) const {
  if (!finitePositive(radius))
    throw inputError("radius: must be a finite positive number (got ", radius, ")");
  return model_->evaluate(radius);
}

CapillaryResult CapillarySolver::solveSuction(Real suction) const {
  if (!finitePositive(suction))
    throw inputError("suction: must be a finite positive number (got ", suction, ")");
  return model_->evaluate(options_.surfaceTension / suction);
}

Real CapillarySolver::waterAreaAt(Real radius) const {
  if (!finitePositive(radius))
    throw inputError("radius: must be a finite positive number (got ", radius, ")");
  return model_->waterArea(radius);
}

CapillaryResult CapillarySolver::solveWaterArea(Real target, std::optional<Real> guess) const {
  if (!finitePositive(target))
    throw inputError("water_area: must be a finite positive number (got ", target, ")");
  const auto pore = model_->poreArea();
  if (pore && target > *pore)
    throw inputError("water_area: ", target, " m^2 exceeds the pore area ", *pore, " m^2");
  if (guess && !finitePositive(*guess))
    throw inputError("guess_radius: must be a finite positive number (got ", *guess, ")");

  const Real scale = model_->lengthScale();
  const Real rMin = 1e-9 * scale, rMax = 1e2 * scale;
  int evaluations = 0;
  auto f = [&](Real r) {
    ++evaluations;
    return model_->waterArea(r) - target;
  };
  // Bracket: step geometrically from the guess (small steps when warm-started).
  Real a = guess ? std::clamp(*guess, rMin, rMax) : 1e-3 * scale;
  const Real factor = guess ? 1.02 : 4.0;
  Real fa = f(a);
  Real b = a, fb = fa;
  Real step = factor;
  while ((fa > 0) == (fb > 0) && fb != 0) {
    a = b, fa = fb;
    b = fa < 0 ? a * step : a / step;
    if (b > rMax || b < rMin) {
      if (fa < 0)
        throw inputError("water_area: ", target, " m^2 is more than the pores can hold (",
                         target + fa, " m^2 at r = ", a, " m)");
      throw inputError("water_area: ", target, " m^2 is too small to resolve (", target + fa,
                       " m^2 at r = ", a, " m)");
    }
    fb = f(b);
    step *= step;  // widen quickly once the guess proved far off
  }
  const RootResult root = brent(f, std::min(a, b), a < b ? fa : fb, std::max(a, b), a < b ? fb : fa,
                                options_.rootTolerance * std::min(a, b));
  CapillaryResult out = model_->evaluate(root.x);
  out.iterations = evaluations;
  out.areaMatched = std::abs(out.waterArea - target) <= 1e-6 * target;
  return out;
}

}  // namespace capnmm
