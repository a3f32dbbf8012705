// SPDX-License-Identifier: MIT
// Ig2_Polygon_Polygon_VertexEdgeGeom.hpp: narrow phase of the grain-based contact, vertex-edge
// contacts between two convex polygons; 2D, SI.
#pragma once

#include <vector>

#include "contact/vertex_edge_geom.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// Ig2_Polygon_Polygon_VertexEdgeGeom: vertex-edge contacts of two convex polygons.
///
/// Every vertex p of one polygon whose signed distance to the other is <= reach is paired with
/// the nearest edge (segment distance) among the other's edges that face it (edge normal opposed
/// to the vertex's outward bisector); for a vertex outside the other polygon only facing edges
/// within reach of its nearest edge count, and if there is none the nearest edge is taken (never
/// a facing edge on the far side); ties go to the lower edge index. Then:
///  - EdgeEdge: an edge adjacent to p is antiparallel to the chosen edge within
///    parallelTolerance. Two overlapping edges thus give two contacts, the overlap's two ends
///    (the paper's decomposition into two angle-edge contacts); length = half the overlap.
///  - AngleAngle: the foot of p lies within cornerTolerance * edge length of an edge end.
///  - AngleEdge: otherwise.
/// A vertex next to a corner of the other polygon whose edge is antiparallel to one of the
/// corner's two edges is paired with that edge (flats in contact keep their normal when they
/// slip a little). When a vertex of A and a vertex of B each land next to the other (mutual
/// corners) only one contact is kept: at the end of two overlapping flats the one whose foot
/// lies on the other flat (the overlap's real end; stable while the slip keeps its sign), else
/// the one with the larger gap (A's on a tie). Output order: A's vertices by index, then
/// B's. Vertices are the current positions, anticlockwise, convex.
class Ig2_Polygon_Polygon_VertexEdgeGeom {
 public:
  Real reach = 0;                      ///< detection distance outside the edge body [m]
  Real parallelTolerance = kPi / 180;  ///< largest angle for antiparallel edges [rad]
  Real cornerTolerance = 0.05;         ///< foot this close to an edge end = angle-angle [-]

  /// Throws InputError naming the field for a negative or non-finite parameter.
  void validate() const;

  std::vector<VertexEdgeGeom> operator()(const std::vector<Vec2>& a, int bodyA,
                                         const std::vector<Vec2>& b, int bodyB) const;
  std::vector<VertexEdgeGeom> operator()(const ConvexPolygon& a, int bodyA, const ConvexPolygon& b,
                                         int bodyB) const {
    return (*this)(a.vertices(), bodyA, b.vertices(), bodyB);
  }
  /// The contacts of operator(), appended to `out` (no allocation once `out` and this thread's
  /// scratch have grown).
  void append(const std::vector<Vec2>& a, int bodyA, const std::vector<Vec2>& b, int bodyB,
              std::vector<VertexEdgeGeom>& out) const;
  /// Same, given edgeNormal(a, j) and edgeNormal(b, j) for every edge j (e.g. computed once per
  /// body and step when a body is in several pairs).
  void append(const std::vector<Vec2>& a, const Vec2* normalsA, int bodyA,
              const std::vector<Vec2>& b, const Vec2* normalsB, int bodyB,
              std::vector<VertexEdgeGeom>& out) const;
  /// Outward unit normal of edge j (vertex j to j+1) of the anticlockwise ring v.
  static Vec2 edgeNormal(const std::vector<Vec2>& v, std::size_t j);
};

}  // namespace capnmm
