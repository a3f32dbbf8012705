// SPDX-License-Identifier: MIT
// pore_cells.hpp: the pore space split into cells, built once per body configuration.
//
// The void (domain minus bodies) falls apart into pores where bodies touch or overlap. Where
// neighbours leave a gap, a throat (the segment between their closest points) is cut across the
// void, so the pore space becomes a set of cells joined by throats. A water bridge across a gap
// closes its throat; the air of cells joined by open throats forms one air pocket.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "capillary/bridge_region.hpp"
#include "capillary/region_ops.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

/// Half the width of the slit cut along a throat [grid steps].
constexpr double kThroatSlitHalfWidth = 8;

/// A thin cut across the segment (a, b), reaching kThroatSlitHalfWidth past both ends; a
/// segment shorter than that half width (bodies that touch: its direction is round-off) is cut
/// along `fallback` [grid units].
ClipperLib::Path slitAcross(const Vec2& a, const Vec2& b, const Vec2& fallback,
                            const IntegerFrame& frame);

/// One cell of the pore space.
struct PoreCell {
  IntRegion region;
  Aabb box;              ///< [m]
  bool open = false;     ///< reaches the border of the domain-free margin (the open outside)
  Real area = 0;         ///< [m^2]
  Vec2 deepPoint{0, 0};  ///< a point far from the cell's boundary [m]
  Real depth = 0;        ///< its distance to the boundary: an air disk this large fits [m]
};

/// A gap between two bodies, cut across the void.
struct Throat {
  int first = -1, second = -1;
  IntPaths slit;               ///< the thin cut, in grid units
  int cellA = -1, cellB = -1;  ///< cells on its two sides (-1: none found)
};

/// Cells and throats of a configuration.
class PoreCells {
 public:
  /// `voidPaths`: the margin `extent` minus the bodies; cells touching its border are open.
  PoreCells(const std::vector<CapillaryBody>& bodies, const std::vector<PairNeck>& gaps,
            const std::vector<std::pair<int, int>>& gapPairs, const IntPaths& voidPaths,
            const IntegerFrame& frame, const Aabb& extent);

  const std::vector<PoreCell>& cells() const { return cells_; }
  const std::vector<Throat>& throats() const { return throats_; }
  /// Cell containing p, or -1.
  int cellAt(const ClipperLib::IntPoint& p) const;
  /// Cells whose boxes overlap `box`.
  std::vector<int> cellsNear(const Aabb& box) const;

 private:
  std::vector<PoreCell> cells_;
  std::vector<Throat> throats_;
  std::unique_ptr<AabbGrid> grid_;
  const IntegerFrame& frame_;
};

}  // namespace capnmm
