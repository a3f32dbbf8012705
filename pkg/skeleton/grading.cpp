// SPDX-License-Identifier: MIT
#include "skeleton/grading.hpp"

#include <algorithm>
#include <numeric>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

Real grainSize(const std::vector<Vec2>& ring, GrainSizeMeasure measure) {
  switch (measure) {
    case GrainSizeMeasure::FeretMax:
      return feretMax(ring);
    case GrainSizeMeasure::FeretMin:
      return feretMin(ring);
    default:
      return areaEquivalentDiameter(signedArea(ring));
  }
}

Real sizeAtMassPassing(std::vector<Real> sizes, Real p) {
  std::vector<Real> masses(sizes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k) masses[k] = sizes[k] * sizes[k];
  return sizeAtMassPassing(sizes, masses, p);
}

Real sizeAtMassPassing(const std::vector<Real>& sizes, const std::vector<Real>& masses, Real p) {
  if (sizes.empty()) return 0;
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sizes[a] < sizes[b]; });
  Real total = 0;
  for (std::size_t k : order) total += masses[k];
  Real below = 0, previousP = 0;
  for (std::size_t r = 0; r < order.size(); ++r) {
    const Real mass = masses[order[r]];
    const Real pk = (below + 0.5 * mass) / total;
    if (p <= pk) {
      if (r == 0) return sizes[order[0]];
      const Real lo = sizes[order[r - 1]], hi = sizes[order[r]];
      const Real t = (p - previousP) / (pk - previousP);
      return std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)));
    }
    below += mass, previousP = pk;
  }
  return sizes[order.back()];
}

}  // namespace capnmm
