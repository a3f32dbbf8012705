// SPDX-License-Identifier: MIT
// contact_cut.hpp: a power cell cut to a grain area by moving its free edges inward, keeping its
// contact edges (and box edges) where they are, so that neighbours touch along them.
#pragma once

#include <vector>

#include "skeleton/power_diagram.hpp"

namespace capnmm {

/// Label of a grain edge made by the cut (a free cell edge moved inward).
constexpr int kCutEdge = -2;

/// A cell cut to a grain: anticlockwise vertices [m] and, for edge k (vertex k to vertex k+1),
/// the label of the cell edge it lies on (the neighbour's site index, -1 on the box) or kCutEdge.
struct CutGrain {
  std::vector<Vec2> vertices;
  std::vector<int> edges;
  Real offset = 0;  ///< how far the free edges were moved inward [m]
};

/// The cell with every edge k for which fixed[k] is false moved inward by a common offset h,
/// found by bisection so that the grain has area `area` [m^2] (the area is continuous and
/// decreasing in h; the whole cell if `area` is not smaller than it). The fixed edges are not
/// moved: the grain's edges on them are parts of the cell edges (cut by the moved edges), with
/// their labels. A moved edge that ends up shorter than `minLength` [m] is put back (kept fixed)
/// and h fitted again. At least one edge must be free; the cell must be non-empty and convex.
CutGrain contactCut(const PowerCell& cell, std::vector<char> fixed, Real area, Real minLength);

}  // namespace capnmm
