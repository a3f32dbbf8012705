// SPDX-License-Identifier: MIT
// vertex_edge_geom.hpp: VertexEdgeGeom, one vertex-edge contact between two polygons (the IGeom
// of the grain-based contact); 2D, SI.
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// How a vertex-edge contact arose (seed paper, Fig. 3).
enum class ContactKind {
  AngleEdge,   ///< a vertex against the interior of an edge
  AngleAngle,  ///< a vertex against an edge near one of its end vertices
  EdgeEdge,    ///< one end of two overlapping antiparallel edges (an angle-edge contact)
};

/// One vertex of the vertex body against one edge of the edge body.
struct VertexEdgeGeom {
  int vertexBody = 0;                         ///< body owning the vertex
  int vertexIndex = 0;                        ///< vertex index in that body's polygon
  int edgeBody = 0;                           ///< body owning the edge
  int edgeIndex = 0;                          ///< edge index (from vertex edgeIndex to edgeIndex+1)
  ContactKind kind = ContactKind::AngleEdge;  ///< classification
  Vec2 vertex{0, 0};                          ///< current vertex position [m]
  Vec2 point{0, 0};                           ///< contact point: vertex - (gap/2) normal [m]
  Vec2 normal{1, 0};                          ///< outward unit normal of the edge [-]
  Vec2 tangent{0, 1};  ///< unit edge direction (edgeIndex -> edgeIndex+1) [-]
  Real gap = 0;  ///< signed normal gap w = normal . (vertex - edge start) [m]; < 0 = penetration
  Real t = 0;    ///< edge parameter of the vertex's foot, clamped to [0, 1] [-]
  Real tangentialPosition = 0;  ///< tangent . (vertex - edge start), unclamped [m]
  Real edgeLength = 0;          ///< current edge length [m]
  Real length = 0;  ///< contact length for cohesion: half the overlap for EdgeEdge, else 0 [m]
};

}  // namespace capnmm
