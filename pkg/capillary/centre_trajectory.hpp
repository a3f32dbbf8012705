// SPDX-License-Identifier: MIT
// centre_trajectory.hpp: the centre trajectory (CT) of a convex body: the locus of centres of
// radius-r menisci that meet its boundary at the contact angle theta.
//
// A meniscus touching the boundary at P with outward normal n has its centre at
// O = P + r R(s theta) n, where R rotates anticlockwise and s = +1 or -1 picks the variant:
//   s = -1 ("clockwise"): the water lies ahead of P along the anticlockwise boundary;
//   s = +1 ("anticlockwise"): the water lies behind P.
// Along an edge the CT is the edge shifted by r R(s theta) n; at a vertex (a rounded corner of
// vanishing radius) the normal sweeps the exterior angle with P fixed, so the CT is an arc of
// radius r about the vertex. The CT is a closed curve of n segments and n arcs.
#pragma once

#include <vector>

#include "geometry/circle_geometry.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// Which side of the contact point the water lies on (see file comment).
enum class CtVariant { Clockwise = -1, Anticlockwise = +1 };

/// One piece of a centre trajectory: an edge segment or a vertex arc.
struct CtPiece {
  bool isArc = false;
  int index = 0;          ///< edge index (segment: edge i -> i+1) or vertex index (arc)
  Vec2 a{0, 0}, b{0, 0};  ///< segment ends
  Vec2 shift{0, 0};       ///< segment: O - P for every centre O on it
  Arc arc;                ///< arc: centred on the vertex, radius r
  Aabb box;

  /// Contact point on the body for a centre O lying on this piece.
  Vec2 contactPoint(const Vec2& o) const { return isArc ? arc.centre : Vec2(o - shift); }
};

/// Pieces of the CT of `shape` for radius r, contact angle theta and the given variant.
std::vector<CtPiece> centreTrajectory(const ConvexPolygon& shape, Real radius, Real theta,
                                      CtVariant variant);

/// Bounding box of a whole CT.
Aabb boundingBox(const std::vector<CtPiece>& ct);

/// A meniscus centre where two CTs cross, with the contact points on both bodies.
struct CtCrossing {
  Vec2 centre{0, 0};
  Vec2 pointFirst{0, 0};   ///< contact point on the first body
  Vec2 pointSecond{0, 0};  ///< contact point on the second body
  int pieceFirst = 0, pieceSecond = 0;
};

/// All crossings of two CTs (duplicates at piece junctions merged).
std::vector<CtCrossing> crossings(const std::vector<CtPiece>& first,
                                  const std::vector<CtPiece>& second, Real lengthTol);

}  // namespace capnmm
