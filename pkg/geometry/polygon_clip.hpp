// SPDX-License-Identifier: MIT
// polygon_clip.hpp: clipping a convex ring by a convex polygon (Sutherland-Hodgman), the cut
// that turns a mesh triangle into a manifold element.
#pragma once

#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// The part of the convex ring `subject` [m] inside `clip`, anticlockwise if `subject` is;
/// consecutive points closer than `mergeTol` [m] are merged. Empty (or fewer than 3 points)
/// when they do not overlap.
std::vector<Vec2> clipConvexRing(const std::vector<Vec2>& subject, const ConvexPolygon& clip,
                                 Real mergeTol);

}  // namespace capnmm
