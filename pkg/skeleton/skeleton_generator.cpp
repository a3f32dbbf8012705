// SPDX-License-Identifier: MIT
#include "skeleton/skeleton_generator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/power_weight_fit.hpp"

namespace capnmm {

namespace {

void validate(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
  if (!(std::isfinite(o.width) && o.width > 0))
    throw inputError("width: must be > 0 (got ", o.width, ")");
  if (!(std::isfinite(o.height) && o.height > 0))
    throw inputError("height: must be > 0 (got ", o.height, ")");
  if (!(std::isfinite(o.porosity) && o.porosity > 0 && o.porosity < 1))
    throw inputError("porosity: must be in (0, 1) (got ", o.porosity, ")");
  if (o.relaxations < 0 || o.relaxations > 1000)
    throw inputError("relaxations: must be in [0, 1000] (got ", o.relaxations, ")");
  if (!(std::isfinite(o.minEdge) && o.minEdge >= 0 && o.minEdge < 0.5))
    throw inputError("minEdge: must be in [0, 0.5) (got ", o.minEdge, ")");
  const Real side = std::min(o.width, o.height);
  if (grading.maxSize() > 0.5 * side)
    throw inputError("width, height: the largest grain (", grading.maxSize(),
                     " m) is wider than half the box's short side (", side, " m)");
}

// Removes, while the shortest edge is shorter than minLength, whichever of its two end vertices
// cuts off the smaller triangle. Dropping a vertex of a convex polygon keeps it convex and
// inside the original.
void cutShortEdges(std::vector<Vec2>& v, Real minLength) {
  while (v.size() > 3) {
    const std::size_t n = v.size();
    std::size_t k = 0;
    for (std::size_t i = 1; i < n; ++i)
      if ((v[(i + 1) % n] - v[i]).squaredNorm() < (v[(k + 1) % n] - v[k]).squaredNorm()) k = i;
    if ((v[(k + 1) % n] - v[k]).norm() >= minLength) return;
    const Vec2 &a = v[(k + n - 1) % n], &b = v[k], &c = v[(k + 1) % n], &d = v[(k + 2) % n];
    const bool dropFirst = std::abs(cross(b - a, c - a)) <= std::abs(cross(c - b, d - b));
    v.erase(v.begin() + static_cast<long>(dropFirst ? k : (k + 1) % n));
  }
}

}  // namespace

Skeleton generateSkeleton(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
  validate(grading, o);
  const Aabb box{Vec2(0, 0), Vec2(o.width, o.height)};
  const Real boxArea = o.width * o.height, solidArea = (1 - o.porosity) * boxArea;
  const Real count = std::round(solidArea / grading.meanGrainArea());
  if (count < 2 || count > 2e5)
    throw inputError("width, height: the box holds ", count,
                     " grains of this grading (must be 2 to 200000)");
  const auto n = static_cast<std::size_t>(count);

  // 1. Sizes, scaled so that the grains fill exactly the solid area.
  SeededRandom rng(o.seed);
  std::vector<Real> sizes = grading.sampleSizes(n, rng);
  Real sampled = 0;
  for (Real d : sizes) sampled += 0.25 * kPi * d * d;
  for (Real& d : sizes) d *= std::sqrt(solidArea / sampled);
  // Cell targets: the grain areas over (1 - porosity), summing to the box area.
  std::vector<Real> targets(n);
  for (std::size_t i = 0; i < n; ++i) targets[i] = 0.25 * kPi * sizes[i] * sizes[i];
  Real targetSum = 0;
  for (Real t : targets) targetSum += t;
  for (Real& t : targets) t *= boxArea / targetSum;

  // 2. Random sites; weight fits alternating with Lloyd steps, then a tight final fit.
  std::vector<Vec2> sites(n);
  for (Vec2& p : sites) {
    const Real x = rng.uniform(), y = rng.uniform();
    p = Vec2(x * o.width, y * o.height);
  }
  std::vector<Real> weights(n, 0);
  Skeleton out;
  PowerWeightFit fit;
  for (int step = 0; step <= o.relaxations; ++step) {
    const bool last = step == o.relaxations;
    fit = fitPowerWeights(sites, targets, box, weights, last ? 1e-9 : 1e-3, last ? 100 : 30);
    out.newtonIterations += fit.iterations;
    weights = fit.weights;
    if (last) break;
    for (std::size_t i = 0; i < n; ++i) sites[i] = ringCentroid(fit.cells[i].vertices);
    // A cell left empty by the moved sites would stall Newton; zero weights (Voronoi) never do.
    for (const PowerCell& c : powerDiagram(sites, weights, box))
      if (c.vertices.empty()) {
        std::fill(weights.begin(), weights.end(), 0);
        break;
      }
  }
  out.cellAreaError = fit.maxRelativeError;

  // 3. Cells to grains: cut short edges, shrink about the centroid to the grain area.
  Real solid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Vec2> v = fit.cells[i].vertices;
    cutShortEdges(v, o.minEdge * sizes[i]);
    const Real area = v.empty() ? 0 : signedArea(v);
    if (!(area > 0))
      throw std::runtime_error("generateSkeleton: power cell " + std::to_string(i) + " is empty");
    const Real scale = std::min(Real(1), std::sqrt(0.25 * kPi * sizes[i] * sizes[i] / area));
    const Vec2 c = ringCentroid(v);
    for (Vec2& p : v) p = c + scale * (p - c);
    solid += scale * scale * area;
    out.sizes.push_back(areaEquivalentDiameter(scale * scale * area));
    out.grains.push_back(std::move(v));
  }
  out.porosity = 1 - solid / boxArea;
  out.d10 = sizeAtMassPassing(out.sizes, 0.1);
  out.d50 = sizeAtMassPassing(out.sizes, 0.5);
  out.d60 = sizeAtMassPassing(out.sizes, 0.6);
  return out;
}

}  // namespace capnmm
