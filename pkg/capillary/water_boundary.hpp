// SPDX-License-Identifier: MIT
// water_boundary.hpp: the boundary of the final water split into wetted solid and free
// interface, the geometry from which the capillary forces follow (doc/theory.md §6).
//
// Every ring of the water is walked with the water on its left. An edge of a ring that lies on
// a body's boundary (both ends and its middle within `tolerance` of it) is wetted solid; the
// others form free chains, each running from a contact line on one body to a contact line on
// the same or another body (or round a closed loop: a bubble, or a drop touching no body).
#pragma once

#include <vector>

#include "capillary/capillary_types.hpp"
#include "capillary/region_ops.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

/// A straight piece of a water ring on a body's boundary, in the ring's direction [m].
struct WettedPiece {
  int body = -1;
  Vec2 from{0, 0}, to{0, 0};
};

/// Consecutive ring edges that bound the water without touching a solid [m].
struct FreeChain {
  std::vector<Vec2> points;  ///< from the contact line on startBody to the one on endBody
  int startBody = -1;        ///< -1 (and endBody -1): a closed loop, touching no body
  int endBody = -1;
};

/// The water's boundary: wetted solid pieces and free chains.
struct WaterBoundary {
  std::vector<WettedPiece> wetted;
  std::vector<FreeChain> free;
};

/// Splits the boundary of `water` (regions on the frame's grid) against the bodies.
WaterBoundary splitWaterBoundary(const std::vector<IntRegion>& water, const IntegerFrame& frame,
                                 const std::vector<CapillaryBody>& bodies, const AabbGrid& bodyGrid,
                                 Real tolerance);

}  // namespace capnmm
