// SPDX-License-Identifier: MIT
#include "geometry/aabb_grid.hpp"

#include <algorithm>

namespace capnmm {

namespace {
constexpr long kMaxCellsPerAxis = 4096;
}

AabbGrid::AabbGrid(const std::vector<Aabb>& boxes, Real cell) : boxes_(boxes), cell_(cell) {
  if (boxes_.empty()) return;
  Aabb all = boxes_[0];
  for (const auto& b : boxes_) all.include(b);
  origin_ = all.lo;
  const Vec2 span = all.hi - all.lo;
  cell_ = std::max({cell_, span.x() / kMaxCellsPerAxis, span.y() / kMaxCellsPerAxis, 1e-300});
  nx_ = std::max(1L, static_cast<long>(span.x() / cell_) + 1);
  ny_ = std::max(1L, static_cast<long>(span.y() / cell_) + 1);
  cells_.resize(static_cast<std::size_t>(nx_ * ny_));
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i)
    forCells(boxes_[i], [&](long c) { cells_[static_cast<std::size_t>(c)].push_back(i); });
}

long AabbGrid::cellX(Real x) const {
  return std::clamp(static_cast<long>((x - origin_.x()) / cell_), 0L, nx_ - 1);
}
long AabbGrid::cellY(Real y) const {
  return std::clamp(static_cast<long>((y - origin_.y()) / cell_), 0L, ny_ - 1);
}

template <class Visit>
void AabbGrid::forCells(const Aabb& box, Visit visit) const {
  const long x0 = cellX(box.lo.x()), x1 = cellX(box.hi.x());
  const long y0 = cellY(box.lo.y()), y1 = cellY(box.hi.y());
  for (long y = y0; y <= y1; ++y)
    for (long x = x0; x <= x1; ++x) visit(y * nx_ + x);
}

std::vector<int> AabbGrid::query(const Aabb& box) const {
  std::vector<int> out;
  if (boxes_.empty()) return out;
  const long x0 = cellX(box.lo.x()), x1 = cellX(box.hi.x());
  const long y0 = cellY(box.lo.y()), y1 = cellY(box.hi.y());
  for (long y = y0; y <= y1; ++y)
    for (long x = x0; x <= x1; ++x)
      for (int i : cells_[static_cast<std::size_t>(y * nx_ + x)]) {
        const Aabb& b = boxes_[static_cast<std::size_t>(i)];
        // A box stored in several cells is reported from the first cell it shares with the query.
        if (x != std::max(x0, cellX(b.lo.x())) || y != std::max(y0, cellY(b.lo.y()))) continue;
        if (b.overlaps(box)) out.push_back(i);
      }
  return out;
}

std::vector<std::pair<int, int>> AabbGrid::overlappingPairs() const {
  std::vector<std::pair<int, int>> out;
  for (const auto& cell : cells_)
    for (std::size_t a = 0; a < cell.size(); ++a)
      for (std::size_t b = a + 1; b < cell.size(); ++b) {
        const int i = std::min(cell[a], cell[b]), j = std::max(cell[a], cell[b]);
        if (boxes_[static_cast<std::size_t>(i)].overlaps(boxes_[static_cast<std::size_t>(j)]))
          out.emplace_back(i, j);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Real suggestedCellSize(const std::vector<Aabb>& boxes, Real minimum) {
  if (boxes.empty()) return std::max(minimum, Real(1));
  std::vector<Real> d;
  d.reserve(boxes.size());
  for (const auto& b : boxes) d.push_back((b.hi - b.lo).norm());
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return std::max(d[d.size() / 2], minimum);
}

}  // namespace capnmm
