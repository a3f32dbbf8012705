// SPDX-License-Identifier: MIT
// mathematical_cover.hpp: MathematicalCover, the regular triangular mesh of the numerical
// manifold method; a node's star of six equilateral triangles is its hexagonal patch.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// MathematicalCover: equilateral triangles of side h [m] covering a box; node n's mathematical
/// patch is the hexagonal star of the (up to six) triangles around it.
///
/// Nodes lie on rows j = 0..rows()-1 at y = y0 + j h sqrt(3)/2, column i at
/// x = x0 + (i + (j odd ? 1/2 : 0)) h; node id n = j columns() + i. Strip j (between rows j and
/// j+1) holds triangles 2 (j (columns()-1) + i) + {0: base on row j, 1: base on row j+1}. The
/// mesh starts at (x0, y0) = (box.lo.x - h, box.lo.y), so a box edge at box.lo.y lies on row 0.
/// Nothing is stored but these parameters: the cover is a cheap value type.
class MathematicalCover {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Covers `box` [m] with triangles of side `spacing` [m]. Throws InputError naming `spacing`
  /// unless 0 < h < inf, and naming the box if it is not finite or hi < lo.
  MathematicalCover(const Aabb& box, Real spacing);

  Real spacing() const { return h_; }       ///< triangle side h [m]
  Real rowPitch() const { return pitch_; }  ///< distance between node rows, h sqrt(3)/2 [m]
  std::size_t columns() const { return nx_; }
  std::size_t rows() const { return ny_; }
  std::size_t nodeCount() const { return nx_ * ny_; }
  std::size_t triangleCount() const { return 2 * (nx_ - 1) * (ny_ - 1); }
  /// The box every point of which lies in some triangle [m] (contains the constructor's box).
  const Aabb& coveredBox() const { return covered_; }

  Vec2 node(std::size_t n) const;  ///< position of node n [m]
  /// Node ids of triangle t, anticlockwise.
  std::array<std::size_t, 3> triangle(std::size_t t) const;
  /// Vertex positions of triangle t [m], anticlockwise.
  std::array<Vec2, 3> triangleVertices(std::size_t t) const;
  /// Ids, ascending, of the triangles whose bounding boxes overlap `box` (those meeting it and a
  /// few neighbours).
  std::vector<std::size_t> trianglesNear(const Aabb& box) const;
  /// A triangle containing p (one of them on a shared edge), or npos outside the mesh.
  std::size_t locate(const Vec2& p) const;

 private:
  Vec2 origin_{0, 0};
  Real h_ = 0, pitch_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
  Aabb covered_;
};

}  // namespace capnmm
