// SPDX-License-Identifier: MIT
// boundary_load.hpp: BoundaryLoad, a force at a material point of a body's boundary (edge and
// position along it), applied to a grain's patch DOFs through the boundary vertices' weights or
// to a rigid body as force and moment. 2D, per unit thickness, SI.
#pragma once

#include <cstddef>

#include "scene/body.hpp"

namespace capnmm {

/// BoundaryLoad: force F on body `body` at x = (1 - t) x_a + t x_b of edge a = edge,
/// b = edge + 1 of its current boundary.
struct BoundaryLoad {
  int body = -1;
  std::size_t edge = 0;
  Real t = 0;        ///< position along the edge, in [0, 1] [-]
  Vec2 force{0, 0};  ///< [N/m]
};

/// The load of `force` at the boundary point of `body` nearest to `point` [m] (the edge of the
/// current boundary closest to it, the foot's parameter clamped to [0, 1]).
BoundaryLoad boundaryLoadAt(const Body& body, const Vec2& point, const Vec2& force);

/// Adds the load to its body: a grain gets (1 - t) F at vertex a and t F at vertex b through
/// their weights (the consistent nodal force of the straight deformed edge); a rigid body the
/// force and its moment about the centroid.
void applyBoundaryLoad(const BoundaryLoad& load, Body& body);

}  // namespace capnmm
