// SPDX-License-Identifier: MIT
#include "skeleton/power_diagram.hpp"

#include <algorithm>

namespace capnmm {

namespace {

// Uniform grid of site indices over the box, about one site per grid cell.
struct SiteGrid {
  SiteGrid(const std::vector<Vec2>& sites, const Aabb& box) : lo(box.lo) {
    const Vec2 size = box.hi - box.lo;
    h = std::sqrt(size.x() * size.y() / std::max<std::size_t>(sites.size(), 1));
    nx = std::max(1, static_cast<int>(std::ceil(size.x() / h)));
    ny = std::max(1, static_cast<int>(std::ceil(size.y() / h)));
    bins.resize(static_cast<std::size_t>(nx * ny));
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const auto [ix, iy] = binOf(sites[i]);
      bins[static_cast<std::size_t>(iy * nx + ix)].push_back(static_cast<int>(i));
    }
  }
  std::pair<int, int> binOf(const Vec2& p) const {
    return {std::clamp(static_cast<int>((p.x() - lo.x()) / h), 0, nx - 1),
            std::clamp(static_cast<int>((p.y() - lo.y()) / h), 0, ny - 1)};
  }
  Vec2 lo;
  Real h = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<int>> bins;
};

}  // namespace

std::vector<PowerCell> powerDiagram(const std::vector<Vec2>& sites,
                                    const std::vector<Real>& weights, const Aabb& box) {
  const SiteGrid grid(sites, box);
  const Real wMax = *std::max_element(weights.begin(), weights.end());
  std::vector<PowerCell> cells(sites.size());
  PowerCell scratch;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Vec2& p = sites[i];
    PowerCell& cell = cells[i];
    cell.vertices = {box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi, Vec2(box.lo.x(), box.hi.y())};
    cell.neighbours = {-1, -1, -1, -1};
    const auto cutByBin = [&](int ix, int iy) {
      if (ix < 0 || iy < 0 || ix >= grid.nx || iy >= grid.ny) return;
      for (int j : grid.bins[static_cast<std::size_t>(iy * grid.nx + ix)]) {
        if (j == static_cast<int>(i) || cell.vertices.empty()) continue;
        // |x-p|^2 - w_i <= |x-q|^2 - w_j  <=>  2 (q-p).x <= |q|^2 - |p|^2 - w_j + w_i
        const Vec2& q = sites[static_cast<std::size_t>(j)];
        clipByHalfPlane(cell, 2 * (q - p),
                        q.squaredNorm() - p.squaredNorm() - weights[j] + weights[i], j, scratch);
      }
    };
    const auto [bx, by] = grid.binOf(p);
    for (int r = 0; r <= std::max(grid.nx, grid.ny); ++r) {
      // Ring r: the bins at Chebyshev distance r from p's bin.
      if (r == 0) cutByBin(bx, by);
      for (int t = -r; t <= r && r > 0; ++t) {
        cutByBin(bx + t, by - r), cutByBin(bx + t, by + r);
        if (t > -r && t < r) cutByBin(bx - r, by + t), cutByBin(bx + r, by + t);
      }
      if (cell.vertices.empty()) break;
      // Sites not yet visited are at least r*h from p. A site q at distance D >= R from p, R the
      // cell's farthest vertex, has |x-q|^2 - w_j >= (D-R)^2 - wMax on the cell, while
      // |x-p|^2 - w_i <= R^2 - w_i there: it cannot cut the cell once (D-R)^2 >= R^2 - w_i + wMax.
      Real reach = 0;
      for (const Vec2& v : cell.vertices) reach = std::max(reach, (v - p).norm());
      const Real gap = r * grid.h - reach;
      if (gap > 0 && gap * gap >= reach * reach - weights[i] + wMax) break;
    }
  }
  return cells;
}

void clipByHalfPlane(PowerCell& cell, const Vec2& n, Real c, int label, PowerCell& scratch) {
  const std::size_t m = cell.vertices.size();
  bool anyOut = false;
  for (const Vec2& v : cell.vertices) anyOut = anyOut || n.dot(v) > c;
  if (!anyOut) return;
  scratch.vertices.clear();
  scratch.neighbours.clear();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2& s = cell.vertices[k];
    const Vec2& e = cell.vertices[(k + 1) % m];
    const Real fs = n.dot(s) - c, fe = n.dot(e) - c;
    const int edge = cell.neighbours[k];
    if (fs <= 0) {
      scratch.vertices.push_back(s);
      scratch.neighbours.push_back(fs == 0 && fe > 0 ? label : edge);
    }
    if ((fs < 0 && fe > 0) || (fs > 0 && fe < 0)) {
      scratch.vertices.push_back(s + (e - s) * (fs / (fs - fe)));
      scratch.neighbours.push_back(fs < 0 ? label : edge);
    }
  }
  if (scratch.vertices.size() < 3) scratch.vertices.clear(), scratch.neighbours.clear();
  std::swap(cell, scratch);
}

Real cellArea(const PowerCell& cell) {
  return cell.vertices.empty() ? 0 : signedArea(cell.vertices);
}

}  // namespace capnmm
