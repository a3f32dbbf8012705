// SPDX-License-Identifier: MIT
// power_diagram.hpp: the power (Laguerre) diagram of weighted sites, clipped to a box, built
// cell by cell from half-planes.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// One cell of a clipped power diagram: anticlockwise vertices [m] and, for edge k (vertex k to
/// vertex k+1), the index of the site across it, or -1 on the box boundary. Empty if the site's
/// weight is too small for it to own any point (a "hidden" site).
struct PowerCell {
  std::vector<Vec2> vertices;
  std::vector<int> neighbours;
};

/// Cells of the power diagram of `sites` [m] with `weights` [m^2] in `box`: cell i is the set of
/// points x of the box with |x - p_i|^2 - w_i <= |x - p_j|^2 - w_j for every j. The sites must
/// lie in the box. Each cell is the box cut by the bisecting half-planes of the sites near it,
/// nearest first; the search stops once no farther site can reach the cell (a proven bound, so
/// the cells are those of the full diagram).
std::vector<PowerCell> powerDiagram(const std::vector<Vec2>& sites,
                                    const std::vector<Real>& weights, const Aabb& box);

/// Keeps the part of `cell` with n.x <= c (Sutherland-Hodgman on one half-plane, carrying the
/// edge labels along; the new edge is labelled `label`); cells left with fewer than 3 vertices
/// become empty. Vertices kept are not moved, and new ones lie on the edges they cut. `scratch`
/// is working storage.
void clipByHalfPlane(PowerCell& cell, const Vec2& n, Real c, int label, PowerCell& scratch);

/// Area of a cell [m^2] (zero for an empty cell).
Real cellArea(const PowerCell& cell);

}  // namespace capnmm
