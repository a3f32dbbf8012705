// SPDX-License-Identifier: MIT
// aabb_grid.hpp: uniform-grid broad phase over axis-aligned boxes (candidate pairs, box queries).
#pragma once

#include <utility>
#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// Buckets boxes into square cells so that overlap queries cost O(boxes nearby), not O(N).
class AabbGrid {
 public:
  /// `cell` is the cell side [m]; boxes spanning many cells are stored in each of them.
  AabbGrid(const std::vector<Aabb>& boxes, Real cell);

  /// Indices of stored boxes overlapping `box` (each once, in a deterministic order).
  std::vector<int> query(const Aabb& box) const;
  /// All pairs (i < j) of stored boxes that overlap, each once.
  std::vector<std::pair<int, int>> overlappingPairs() const;

 private:
  long cellX(Real x) const;
  long cellY(Real y) const;
  template <class Visit>
  void forCells(const Aabb& box, Visit visit) const;

  std::vector<Aabb> boxes_;
  Real cell_;
  Vec2 origin_;
  long nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

/// A cell size suited to a set of boxes: their median diagonal, at least `minimum`.
Real suggestedCellSize(const std::vector<Aabb>& boxes, Real minimum);

}  // namespace capnmm
