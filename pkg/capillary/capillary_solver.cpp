// SPDX-License-Identifier: MIT
#include "capillary/capillary_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "capillary/root_finder.hpp"
#include "capillary/water_model.hpp"
#include "core/errors.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

namespace {

// The volume-controlled solve stops once the water area matches the target this closely [-].
constexpr Real kAreaTolerance = 1e-7;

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
  if (!(o.contactTolerance >= 0) || !std::isfinite(o.contactTolerance))
    throw inputError("contact_tolerance: must be a finite number >= 0 (got ", o.contactTolerance,
                     " m)");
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

// The middle of the bodies' box rounded to a multiple of the power of two at or above its size:
// a vertex minus it is exact (both are multiples of the vertex's last digit, and the difference
// is smaller than the vertex), so the local frame adds no round-off.
Vec2 localOrigin(const std::vector<CapillaryBody>& bodies) {
  Aabb box = bodies.front().shape.aabb();
  for (const auto& b : bodies) box.include(b.shape.aabb());
  const Real size = std::max((box.hi - box.lo).maxCoeff(), std::numeric_limits<Real>::min());
  const Real grid = std::exp2(std::ceil(std::log2(size)));
  const Vec2 middle = 0.5 * (box.lo + box.hi);
  return {grid * std::round(middle.x() / grid), grid * std::round(middle.y() / grid)};
}

Ring moved(Ring ring, const Vec2& by) {
  for (Vec2& p : ring) p += by;
  return ring;
}

}  // namespace

CapillarySolver::CapillarySolver(std::vector<CapillaryBody> bodies, CapillaryOptions options)
    : bodies_(std::move(bodies)), options_(std::move(options)) {
  validateOptions(options_);
  if (options_.domain) options_.domain = ConvexPolygon(*options_.domain, "domain").vertices();
  validateBodies(bodies_, options_.maxOverlap);
  origin_ = localOrigin(bodies_);
  CapillaryOptions local = options_;
  if (local.domain) local.domain = moved(*local.domain, -origin_);
  for (const auto& b : bodies_)
    local_.push_back({ConvexPolygon(moved(b.shape.vertices(), -origin_), "body"), b.contactAngle,
                      b.wall});
  model_ = std::make_shared<const WaterModel>(local_, local);
}

CapillaryResult CapillarySolver::placed(CapillaryResult r) const {
  // Without a domain all the water counts, wherever it is: a given pore area that holds less
  // than that belongs to some domain the solver was not told of.
  if (options_.poreArea && !options_.domain && r.saturation && *r.saturation > 1 + 1e-9)
    throw inputError("pore_area: ", *options_.poreArea, " m^2 is less than the water (",
                     r.waterArea, " m^2, Sr = ", *r.saturation,
                     "), which is counted everywhere without a domain: give the domain that the "
                     "pore area belongs to");
  for (auto& m : r.menisci) m.centre += origin_, m.point1 += origin_, m.point2 += origin_;
  for (auto& l : r.loads) l.point += origin_;
  for (auto& w : r.water) {
    w.outer = moved(std::move(w.outer), origin_);
    for (auto& hole : w.holes) hole = moved(std::move(hole), origin_);
  }
  return r;
}

std::optional<Real> CapillarySolver::poreArea() const { return model_->poreArea(); }

CapillaryResult CapillarySolver::solveRadius(Real radius) const {
  if (!finitePositive(radius))
    throw inputError("radius: must be a finite positive number (got ", radius, ")");
  return placed(model_->evaluate(radius));
}

CapillaryResult CapillarySolver::solveSuction(Real suction) const {
  if (!finitePositive(suction))
    throw inputError("suction: must be a finite positive number (got ", suction, ")");
  return placed(model_->evaluate(options_.surfaceTension / suction));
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
  if (options_.domain && pore && target > *pore)
    throw inputError("water_area: ", target, " m^2 exceeds the pore area ", *pore,
                     " m^2 of the domain");
  if (guess && !finitePositive(*guess))
    throw inputError("guess_radius: must be a finite positive number (got ", *guess, ")");

  // Bracket the root in x = ln r: step by a power law area ~ r^p fitted to the last two
  // evaluations (p = 2 to start), overshooting by a fifth so the next point usually brackets,
  // and never by more than a factor 4 in r (evaluations at large r are the expensive ones).
  const Real scale = model_->lengthScale();
  const Real xMin = std::log(1e-9 * scale), xMax = std::log(1e2 * scale);
  int evaluations = 0;
  auto excess = [&](Real x) {
    ++evaluations;
    return model_->waterArea(std::exp(x)) - target;
  };
  // Cold start from small menisci (a hundredth of a typical body), where evaluations are cheap.
  Real x =
      guess ? std::clamp(std::log(*guess), xMin, xMax) : std::log(1e-2 * model_->typicalSize());
  Real f = excess(x);
  Real xOld = x, fOld = f;
  for (bool first = true; f != 0; first = false) {
    Real step = std::log(4.0);
    if (f + target > 0) {
      Real p = 2;
      if (!first && fOld + target > 0 && fOld != f)
        p = std::clamp(std::log((f + target) / (fOld + target)) / (x - xOld), 0.5, 4.0);
      step = 1.2 * std::log(target / (f + target)) / p;
      step = std::copysign(std::clamp(std::abs(step), 1e-6, std::log(4.0)), step);
    }
    xOld = x, fOld = f;
    x += step;
    if (x > xMax || x < xMin) {
      if (fOld < 0)
        throw inputError("water_area: ", target, " m^2 is more than the pores can hold (",
                         fOld + target, " m^2 at r = ", std::exp(xOld), " m)");
      throw inputError("water_area: ", target, " m^2 is too small to resolve (", fOld + target,
                       " m^2 at r = ", std::exp(xOld), " m)");
    }
    f = excess(x);
    if ((f > 0) != (fOld > 0)) break;
  }
  const bool ascending = xOld < x;
  const RootResult root =
      brent(excess, ascending ? xOld : x, ascending ? fOld : f, ascending ? x : xOld,
            ascending ? f : fOld, options_.rootTolerance, kAreaTolerance * target);
  // Where the area jumps across the target, a bridge would need more water than there is (one
  // forming across a gap, or stretched past rupture): take the side without it.
  const bool jump = std::abs(root.fx) > 1e-6 * target && root.fx > 0 && root.fxOther < 0;
  CapillaryResult out = placed(model_->evaluate(std::exp(jump ? root.xOther : root.x)));
  out.iterations = evaluations;
  out.areaMatched = std::abs(out.waterArea - target) <= 1e-6 * target;
  return out;
}

}  // namespace capnmm
