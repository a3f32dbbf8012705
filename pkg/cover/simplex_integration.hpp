// SPDX-License-Identifier: MIT
// simplex_integration.hpp: exact integrals of 1, x, y, x^2, xy, y^2 over a polygon (simplex
// integration: the sum over the signed triangles (origin, v_i, v_i+1), i.e. Green's theorem).
#pragma once

#include <vector>

#include "core/math.hpp"

namespace capnmm {

using Mat2 = Eigen::Matrix<Real, 2, 2>;

/// PolygonMoments: integrals over a polygon of the monomials of degree <= 2 in the coordinates
/// (x, y) measured from `origin`; signed (positive for an anticlockwise ring).
struct PolygonMoments {
  Vec2 origin{0, 0};            ///< the point the coordinates are measured from [m]
  Real area = 0;                ///< integral of 1 [m^2]
  Real x = 0, y = 0;            ///< integrals of x, y [m^3]
  Real xx = 0, xy = 0, yy = 0;  ///< integrals of x^2, xy, y^2 [m^4]

  /// Centroid in absolute coordinates [m].
  Vec2 centroid() const { return origin + Vec2(x, y) / area; }
  /// Second moments about the centroid, J = integral of (p - c)(p - c)^T [m^4].
  Mat2 centralSecondMoment() const;
};

/// Exact moments of the closed ring `ring` [m] (any simple polygon), coordinates measured from
/// `origin`. Choose an origin near the ring (e.g. its first vertex) to avoid cancellation.
PolygonMoments polygonMoments(const std::vector<Vec2>& ring, const Vec2& origin = Vec2(0, 0));

}  // namespace capnmm
