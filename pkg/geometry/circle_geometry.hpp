// SPDX-License-Identifier: MIT
// circle_geometry.hpp: exact intersections of segments and circular arcs, and arc polygonisation.
#pragma once

#include <vector>

#include "core/math.hpp"

namespace capnmm {

/// Anticlockwise circular arc: centre, radius, start angle, sweep >= 0 [rad].
struct Arc {
  Vec2 centre{0, 0};
  Real radius = 0;
  Real start = 0;
  Real sweep = 0;
  Vec2 pointAt(Real angle) const { return centre + radius * unitAt(angle); }
  /// True if the polar angle `angle` lies on the arc, within `tol` [rad] of its ends.
  bool containsAngle(Real angle, Real tol) const;
};

/// Intersection points of segments [a,b] and [c,d] (none when parallel).
std::vector<Vec2> intersectSegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                                    Real tol);
/// Intersection points of segment [a,b] with an arc.
std::vector<Vec2> intersectSegmentArc(const Vec2& a, const Vec2& b, const Arc& arc, Real tol);
/// Intersection points of two arcs.
std::vector<Vec2> intersectArcs(const Arc& p, const Arc& q, Real tol);
/// Parameters t in [0,1] where segment [a,b] meets the circle (centre, radius).
std::vector<Real> segmentCircleParameters(const Vec2& a, const Vec2& b, const Vec2& centre,
                                          Real radius);

/// Polyline replacing the arc from `from` clockwise by `sweep` about `centre` (radius `radius`),
/// with at least two chords and at most `step` [rad] per chord. The ends lie on the circle; the
/// interior vertices sit slightly outside so that the fan from the centre has the exact sector
/// area: regions bounded by the polyline keep the area of the true arc. Ends excluded.
std::vector<Vec2> areaPreservingArcInterior(const Vec2& centre, Real radius, Real fromAngle,
                                            Real sweep, Real step);

}  // namespace capnmm
