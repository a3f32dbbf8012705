// SPDX-License-Identifier: MIT
#include "skeleton/skeleton_generator.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "skeleton/contact_cut.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/power_weight_fit.hpp"

namespace capnmm {

namespace {

// Throws InputError naming the first option out of range.
void validate(const SkeletonOptions& o) {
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
  if (o.cut != GrainCut::Contact && o.cut != GrainCut::Shrink)
    throw inputError("cut: must be Contact or Shrink (got ", static_cast<int>(o.cut), ")");
  if (o.maxContacts < 1 || o.maxContacts > 12)
    throw inputError("maxContacts: must be in [1, 12] (got ", o.maxContacts, ")");
  if (o.size != GrainSizeMeasure::Area && o.size != GrainSizeMeasure::FeretMax &&
      o.size != GrainSizeMeasure::FeretMin)
    throw inputError("size: must be Area, FeretMax or FeretMin (got ", static_cast<int>(o.size),
                     ")");
}

// Throws unless the largest grain of `grading` is at most half the box's short side.
void checkLargestGrain(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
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

// Length along which grains i and j touch: the overlap of their edges on the cell edge they
// share (both lie on it up to round-off, so it is measured along grain i's), 0 if none.
Real sharedLength(const std::vector<std::vector<Vec2>>& grains,
                  const std::vector<std::vector<int>>& labels, std::size_t i, std::size_t j) {
  const std::vector<int>&li = labels[i], &lj = labels[j];
  const auto ei = std::find(li.begin(), li.end(), static_cast<int>(j));
  const auto ej = std::find(lj.begin(), lj.end(), static_cast<int>(i));
  if (ei == li.end() || ej == lj.end()) return 0;
  const std::vector<Vec2>&a = grains[i], &b = grains[j];
  const auto k = static_cast<std::size_t>(ei - li.begin());
  const auto m = static_cast<std::size_t>(ej - lj.begin());
  const Vec2 p = a[k], u = (a[(k + 1) % a.size()] - p).normalized();
  const Real length = (a[(k + 1) % a.size()] - p).norm();
  const Real t0 = (b[m] - p).dot(u), t1 = (b[(m + 1) % b.size()] - p).dot(u);
  return std::max(Real(0),
                  std::min(length, std::max(t0, t1)) - std::max(Real(0), std::min(t0, t1)));
}

// Grains of the Contact cut and, for each grain edge, its cell edge label or kCutEdge.
// Candidate pairs (neighbours, by decreasing shared edge length over the smaller size) are
// accepted while both grains have fewer than maxContacts and keep a free edge; the grains are
// cut; a contact left shorter than minEdge * d is given up (both grains move that edge); the
// choice among the candidates not yet tried is repeated with the freed places until none is added.
void contactGrains(const std::vector<PowerCell>& cells, const std::vector<Real>& sizes,
                   const std::vector<Real>& areas, int maxContacts, Real minEdge,
                   std::vector<std::vector<Vec2>>& grains, std::vector<std::vector<int>>& labels) {
  struct Candidate {
    Real length;
    std::size_t i, ki, j, kj;
    enum { Untried, Active, GivenUp } state = Untried;
  };
  const std::size_t n = cells.size();
  std::vector<Candidate> candidates;
  std::vector<int> degree(n, 0), freeEdges(n, 0);
  std::vector<std::vector<char>> fixed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PowerCell& c = cells[i];
    fixed[i].assign(c.vertices.size(), 0);
    for (std::size_t k = 0; k < c.vertices.size(); ++k) {
      const int j = c.neighbours[k];
      if (j < 0) fixed[i][k] = 1;  // box edges stay: grains touch the walls
      freeEdges[i] += j >= 0;
      if (j <= static_cast<int>(i)) continue;
      const std::vector<int>& back = cells[static_cast<std::size_t>(j)].neighbours;
      const auto kj = std::find(back.begin(), back.end(), static_cast<int>(i));
      if (kj == back.end()) continue;  // a vanishing edge seen from one side only
      const Real length = (c.vertices[(k + 1) % c.vertices.size()] - c.vertices[k]).norm() /
                          std::min(sizes[i], sizes[static_cast<std::size_t>(j)]);
      candidates.push_back(
          {length, i, k, static_cast<std::size_t>(j), static_cast<std::size_t>(kj - back.begin())});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.length > b.length; });
  grains.assign(n, {}), labels.assign(n, {});
  std::vector<char> stale(n, 1);
  for (bool added = true; added;) {
    added = false;
    for (Candidate& c : candidates) {
      if (c.state != Candidate::Untried || degree[c.i] >= maxContacts ||
          degree[c.j] >= maxContacts || freeEdges[c.i] <= 1 || freeEdges[c.j] <= 1)
        continue;
      c.state = Candidate::Active, added = true;
      ++degree[c.i], ++degree[c.j], --freeEdges[c.i], --freeEdges[c.j];
      fixed[c.i][c.ki] = fixed[c.j][c.kj] = 1, stale[c.i] = stale[c.j] = 1;
    }
    for (bool givenUp = true; givenUp;) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!stale[i]) continue;
        CutGrain g = contactCut(cells[i], fixed[i], areas[i], minEdge * sizes[i]);
        grains[i] = std::move(g.vertices), labels[i] = std::move(g.edges), stale[i] = 0;
      }
      givenUp = false;
      for (Candidate& c : candidates) {
        if (c.state != Candidate::Active ||
            sharedLength(grains, labels, c.i, c.j) >= minEdge * std::min(sizes[c.i], sizes[c.j]))
          continue;
        c.state = Candidate::GivenUp, givenUp = true;
        --degree[c.i], --degree[c.j], ++freeEdges[c.i], ++freeEdges[c.j];
        fixed[c.i][c.ki] = fixed[c.j][c.kj] = 0, stale[c.i] = stale[c.j] = 1;
      }
    }
  }
}

// The skeleton whose area-equivalent diameters follow `grading` (options validated).
Skeleton generateByArea(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
  checkLargestGrain(grading, o);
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

  // 3. Cells to grains.
  std::vector<Real> areas(n);
  for (std::size_t i = 0; i < n; ++i) {
    areas[i] = 0.25 * kPi * sizes[i] * sizes[i];
    if (!(cellArea(fit.cells[i]) > 0))
      throw std::runtime_error("generateSkeleton: power cell " + std::to_string(i) + " is empty");
  }
  out.grains.resize(n);
  if (o.cut == GrainCut::Contact) {
    std::vector<std::vector<int>> labels;
    contactGrains(fit.cells, sizes, areas, o.maxContacts, std::max(o.minEdge, Real(1e-6)),
                  out.grains, labels);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<int> across;
      for (int j : labels[i])
        if (j > static_cast<int>(i)) across.push_back(j);
      std::sort(across.begin(), across.end());
      for (int j : across)
        if (const Real length = sharedLength(out.grains, labels, i, static_cast<std::size_t>(j));
            length > 0)
          out.contacts.push_back({static_cast<int>(i), j, length});
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Vec2> v = fit.cells[i].vertices;
      cutShortEdges(v, o.minEdge * sizes[i]);
      const Real scale = std::min(Real(1), std::sqrt(areas[i] / signedArea(v)));
      const Vec2 c = ringCentroid(v);
      for (Vec2& p : v) p = c + scale * (p - c);
      out.grains[i] = std::move(v);
    }
  }
  Real solid = 0;
  for (const std::vector<Vec2>& v : out.grains) {
    const Real area = signedArea(v);
    solid += area;
    out.sizes.push_back(areaEquivalentDiameter(area));
  }
  out.porosity = 1 - solid / boxArea;
  out.d10 = sizeAtMassPassing(out.sizes, 0.1);
  out.d50 = sizeAtMassPassing(out.sizes, 0.5);
  out.d60 = sizeAtMassPassing(out.sizes, 0.6);
  return out;
}

// Replaces the skeleton's sizes and d10, d50, d60 by those in `measure` (mass = grain area).
void measureSizes(Skeleton& s, GrainSizeMeasure measure) {
  std::vector<Real> masses;
  s.sizes.clear();
  for (const std::vector<Vec2>& g : s.grains) {
    s.sizes.push_back(grainSize(g, measure));
    masses.push_back(signedArea(g));
  }
  s.d10 = sizeAtMassPassing(s.sizes, masses, 0.1);
  s.d50 = sizeAtMassPassing(s.sizes, masses, 0.5);
  s.d60 = sizeAtMassPassing(s.sizes, masses, 0.6);
}

constexpr Real kD50Tolerance = 0.005;  // relative d50 error in options.size that ends the passes
constexpr Real kCuTolerance = 0.01;    // relative d60/d10 error that ends the passes
constexpr int kMaxSizePasses = 8;      // generations at most for a caliper measure

// The skeleton whose sizes in options.size follow `grading`: generations with the area grading
// `grading`.stretched(f, s), f = s = 1 first. Each pass measures the gains
// g50 = ln(achieved d50 / f) and gCu = ln(achieved d60/d10) / s (in the measure); the next pass
// takes f = target d50 / exp(mean g50) and s = ln(target d60/d10) / mean gCu, averaged over the
// passes so far (one skeleton's scatter is not chased). It stops once d50 and d60/d10 are within
// tolerance; the pass closest to the target (largest relative error, cu's halved) is kept.
Skeleton generateInMeasure(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
  const Real d50 = grading.sizeAtPassing(0.5);
  const Real cu = grading.sizeAtPassing(0.6) / grading.sizeAtPassing(0.1);
  Skeleton best;
  Real factor = 1, stretch = 1, bestError = std::numeric_limits<Real>::infinity();
  Real sumG50 = 0, sumGCu = 0;
  int pass = 0;
  for (bool met = false; pass < kMaxSizePasses && !met;) {
    Skeleton s = generateByArea(grading.stretched(factor, stretch), o);
    measureSizes(s, o.size);
    ++pass;
    const Real achievedCu = s.d60 / s.d10;
    const Real e50 = std::abs(s.d50 / d50 - 1), eCu = std::abs(achievedCu / cu - 1);
    met = e50 <= kD50Tolerance && eCu <= kCuTolerance;
    sumG50 += std::log(s.d50 / factor), sumGCu += std::log(achievedCu) / stretch;
    factor = d50 / std::exp(sumG50 / pass), stretch = std::log(cu) / (sumGCu / pass);
    if (const Real error = std::max(e50, 0.5 * eCu); error < bestError)
      best = std::move(s), bestError = error;
  }
  best.passes = pass;
  return best;
}

}  // namespace

Skeleton generateSkeleton(const GrainSizeDistribution& grading, const SkeletonOptions& o) {
  validate(o);
  return o.size == GrainSizeMeasure::Area ? generateByArea(grading, o)
                                          : generateInMeasure(grading, o);
}

}  // namespace capnmm
