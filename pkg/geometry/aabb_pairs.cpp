// SPDX-License-Identifier: MIT
#include "geometry/aabb_pairs.hpp"

#include <algorithm>

#include "geometry/aabb_grid.hpp"

namespace capnmm {

namespace {

// Above this many large boxes (walls, plates) the general AabbGrid is used instead.
constexpr std::size_t kMaxLargeBoxes = 64;

// Larger side of a box [m].
Real extent(const Aabb& b) { return std::max(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()); }

}  // namespace

std::vector<std::pair<int, int>> overlappingBoxPairs(const std::vector<Aabb>& boxes) {
  const std::size_t n = boxes.size();
  if (n < 2) return {};
  std::vector<Real> sizes(n);
  for (std::size_t i = 0; i < n; ++i) sizes[i] = extent(boxes[i]);
  std::vector<Real> sorted = sizes;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(n / 2), sorted.end());
  const Real largeAbove = 4 * sorted[n / 2];
  std::vector<int> large;
  Real cell = 0;
  Aabb corners{{0, 0}, {0, 0}};
  bool anySmall = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (sizes[i] > largeAbove) {
      large.push_back(static_cast<int>(i));
      continue;
    }
    cell = std::max(cell, sizes[i]);
    if (!anySmall) corners = {boxes[i].lo, boxes[i].lo}, anySmall = true;
    corners.include(boxes[i].lo);
  }
  if (large.size() > kMaxLargeBoxes)
    return AabbGrid(boxes, suggestedCellSize(boxes, 1e-12)).overlappingPairs();
  // Cells 1 % larger than the largest small box (a margin far above round-off), and no more
  // than about 4 per box.
  const Vec2 span = corners.hi - corners.lo;
  cell = std::max({1.01 * cell, span.x() / 4096, span.y() / 4096, Real(1e-300)});
  long nx = 1, ny = 1;
  for (;;) {
    nx = static_cast<long>(span.x() / cell) + 1;
    ny = static_cast<long>(span.y() / cell) + 1;
    if (nx * ny <= 4 * static_cast<long>(n) + 16) break;
    cell *= 1.5;
  }
  const auto cellX = [&](Real x) {
    return std::clamp(static_cast<long>((x - corners.lo.x()) / cell), 0L, nx - 1);
  };
  const auto cellY = [&](Real y) {
    return std::clamp(static_cast<long>((y - corners.lo.y()) / cell), 0L, ny - 1);
  };
  // Small boxes by cell (compressed rows), each cell's ids ascending.
  std::vector<int> start(static_cast<std::size_t>(nx * ny + 1), 0), filed(n);
  std::vector<long> home(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (sizes[i] <= largeAbove) {
      home[i] = cellY(boxes[i].lo.y()) * nx + cellX(boxes[i].lo.x());
      ++start[static_cast<std::size_t>(home[i]) + 1];
    }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (home[i] >= 0)
      filed[static_cast<std::size_t>(fill[static_cast<std::size_t>(home[i])]++)] =
          static_cast<int>(i);

  std::vector<std::pair<int, int>> out;
  std::vector<int> partners;
  for (std::size_t i = 0; i < n; ++i) {
    const Aabb& b = boxes[i];
    const int id = static_cast<int>(i);
    partners.clear();
    if (home[i] < 0) {
      for (std::size_t j = i + 1; j < n; ++j)
        if (b.overlaps(boxes[j])) partners.push_back(static_cast<int>(j));
    } else {
      const long x0 = std::max(0L, cellX(b.lo.x()) - 1), x1 = cellX(b.hi.x());
      const long y0 = std::max(0L, cellY(b.lo.y()) - 1), y1 = cellY(b.hi.y());
      for (long y = y0; y <= y1; ++y)
        for (long x = x0; x <= x1; ++x) {
          const auto c = static_cast<std::size_t>(y * nx + x);
          for (int k = start[c]; k < start[c + 1]; ++k) {
            const int j = filed[static_cast<std::size_t>(k)];
            if (j > id && b.overlaps(boxes[static_cast<std::size_t>(j)])) partners.push_back(j);
          }
        }
      for (int j : large)
        if (j > id && b.overlaps(boxes[static_cast<std::size_t>(j)])) partners.push_back(j);
    }
    std::sort(partners.begin(), partners.end());
    for (int j : partners) out.emplace_back(id, j);
  }
  return out;
}

}  // namespace capnmm
