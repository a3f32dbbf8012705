// SPDX-License-Identifier: MIT
// aabb_pairs.hpp: all pairs of overlapping boxes in one pass over a flat grid (the broad phase of
// the mechanics, run every step), the same list as AabbGrid::overlappingPairs.
#pragma once

#include <utility>
#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// Pairs (i < j) of overlapping boxes, ascending. Boxes up to 4 times the median extent are
/// filed once, by the cell of their low corner, on a grid of cells a little larger than any of
/// them, so each meets the others in the cells from one below-left of its low corner to its
/// high corner; the few larger ones (walls, plates) are tested against every box. With more
/// than 64 large boxes it falls back to AabbGrid.
std::vector<std::pair<int, int>> overlappingBoxPairs(const std::vector<Aabb>& boxes);

}  // namespace capnmm
