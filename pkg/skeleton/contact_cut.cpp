// SPDX-License-Identifier: MIT
#include "skeleton/contact_cut.hpp"

#include <algorithm>

namespace capnmm {

namespace {

// The cell with its free edges moved inward by h; moved edges are labelled by -3 - k (k the
// cell edge) so that they can be traced back.
PowerCell moved(const PowerCell& cell, const std::vector<char>& fixed, Real h) {
  PowerCell out = cell, scratch;
  const std::size_t n = cell.vertices.size();
  for (std::size_t k = 0; k < n && !out.vertices.empty(); ++k) {
    if (fixed[k]) continue;
    const Vec2 &a = cell.vertices[k], &b = cell.vertices[(k + 1) % n];
    const Vec2 normal = perpRight(b - a).normalized();  // outward (anticlockwise cell)
    clipByHalfPlane(out, normal, normal.dot(a) - h, -3 - static_cast<int>(k), scratch);
  }
  return out;
}

}  // namespace

CutGrain contactCut(const PowerCell& cell, std::vector<char> fixed, Real area, Real minLength) {
  if (area >= cellArea(cell)) return CutGrain{cell.vertices, cell.neighbours, 0};
  Real reach = 0;  // the cell's diameter: moving a free edge that far empties the cell
  for (const Vec2& p : cell.vertices)
    for (const Vec2& q : cell.vertices) reach = std::max(reach, (p - q).norm());
  for (;;) {
    Real lo = 0, hi = reach;
    for (int it = 0; it < 200; ++it) {
      const Real mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;
      (cellArea(moved(cell, fixed, mid)) > area ? lo : hi) = mid;
    }
    const PowerCell below = moved(cell, fixed, hi), above = moved(cell, fixed, lo);
    const bool useBelow = area - cellArea(below) < cellArea(above) - area;
    const Real h = useBelow ? hi : lo;
    PowerCell grain = useBelow ? below : above;
    // Moved edges shorter than minLength are put back, and h fitted again.
    bool refit = false;
    for (std::size_t k = 0, n = grain.vertices.size(); k < n; ++k) {
      const int label = grain.neighbours[k];
      if (label > -3 || (grain.vertices[(k + 1) % n] - grain.vertices[k]).norm() >= minLength)
        continue;
      fixed[static_cast<std::size_t>(-3 - label)] = 1;
      refit = true;
    }
    if (refit && std::find(fixed.begin(), fixed.end(), 0) != fixed.end()) continue;
    for (int& label : grain.neighbours)
      if (label <= -3) label = kCutEdge;
    return CutGrain{std::move(grain.vertices), std::move(grain.neighbours), h};
  }
}

}  // namespace capnmm
