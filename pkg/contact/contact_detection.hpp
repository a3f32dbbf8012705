// SPDX-License-Identifier: MIT
// contact_detection.hpp: broad phase (uniform grid on bounding boxes inflated by the reach) then
// the vertex-edge narrow phase over all bodies; 2D, SI.
#pragma once

#include <vector>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"

namespace capnmm {

/// All vertex-edge contacts among `bodies` (current vertices, anticlockwise, convex; body id =
/// index). Candidate pairs (i < j) come from an AabbGrid of the boxes inflated by ig.reach,
/// so the cost grows with the contacts, not N^2; each pair's contacts follow ig(i, j), pairs in
/// increasing (i, j).
std::vector<VertexEdgeGeom> detectContacts(const std::vector<std::vector<Vec2>>& bodies,
                                           const Ig2_Polygon_Polygon_VertexEdgeGeom& ig);

}  // namespace capnmm
