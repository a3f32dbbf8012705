// SPDX-License-Identifier: MIT
// random_packing.hpp: a benchmark scene: random convex polygons on a jittered triangular lattice,
// nearly touching, inside a box of four walls. Deterministic for a given seed.
#pragma once

#include <random>
#include <vector>

#include "capillary/capillary_types.hpp"

namespace capnmm::bench {

/// About `grains` random convex polygons (5 to 9 vertices) of mean size `size` [m] in a box.
inline std::vector<CapillaryBody> randomPacking(int grains, Real size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> unit(0, 1);
  const int columns = std::max(2, static_cast<int>(std::sqrt(grains)));
  const int rows = (grains + columns - 1) / columns;
  const Real pitch = size, rowPitch = size * std::sqrt(3.0) / 2;
  std::vector<CapillaryBody> bodies;
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns && static_cast<int>(bodies.size()) < grains; ++col) {
      const Vec2 centre((col + 0.5 * (row % 2) + 0.5) * pitch, (row + 0.5) * rowPitch);
      // Circumradius chosen so neighbours nearly touch; vertices at random angles.
      const Real radius = 0.5 * pitch * (0.93 + 0.1 * unit(rng));
      const int n = 5 + static_cast<int>(unit(rng) * 5);
      std::vector<Real> angles;
      for (int k = 0; k < n; ++k) angles.push_back((k + 0.35 * (unit(rng) - 0.5)) * 2 * kPi / n);
      const Real spin = 2 * kPi * unit(rng);
      std::vector<Vec2> v;
      for (Real a : angles) v.push_back(centre + radius * unitAt(a + spin));
      bodies.push_back({ConvexPolygon(v, "grain"), 5 * kPi / 180, false});
    }
  const Real width = (columns + 1) * pitch, height = (rows + 0.3) * rowPitch, t = 0.5 * size;
  auto wall = [&](Real x0, Real y0, Real x1, Real y1) {
    bodies.push_back(
        {ConvexPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, "wall"), 60 * kPi / 180, true});
  };
  wall(-t, -t, width + t, 0);
  wall(-t, height, width + t, height + t);
  wall(-t, 0, 0, height);
  wall(width, 0, width + t, height);
  return bodies;
}

}  // namespace capnmm::bench
