// SPDX-License-Identifier: MIT
// region_ops.hpp: boolean operations on polygonal regions through Clipper's exact integer
// arithmetic (robust when thousands of water wedges share edges with grain boundaries).
#pragma once

#include <polyclipping/clipper.hpp>
#include <vector>

#include "capillary/capillary_types.hpp"

namespace capnmm {

using IntPaths = ClipperLib::Paths;

/// Maps metres to Clipper's 64-bit integer grid over a fixed bounding box (about 2^50 steps).
class IntegerFrame {
 public:
  explicit IntegerFrame(const Aabb& extent);
  ClipperLib::IntPoint toInt(const Vec2& p) const;
  Vec2 toReal(const ClipperLib::IntPoint& p) const;
  ClipperLib::Path toPath(const Ring& ring) const;
  Ring toRing(const ClipperLib::Path& path) const;
  /// Length [m] -> grid units.
  double toUnits(Real length) const { return length * scale_; }
  /// Signed area of paths [m^2] (holes negative).
  Real area(const IntPaths& paths) const;
  /// Bounding box of non-empty paths [m].
  Aabb box(const IntPaths& paths) const;

 private:
  Vec2 origin_;
  Real scale_;
};

/// Union of regions (non-zero fill).
IntPaths unite(const IntPaths& a);
/// a \ b.
IntPaths subtract(const IntPaths& a, const IntPaths& b);
/// a ∩ b.
IntPaths intersect(const IntPaths& a, const IntPaths& b);

/// The regions grown by `units` grid steps and shrunk back (a closing): pieces less than
/// 2 `units` apart join, and nothing else moves by more than a few steps.
IntPaths closeGaps(const IntPaths& a, double units);

/// The band of half width `units` grid steps along an open polyline (square-cut ends at its
/// first and last point).
IntPaths thicken(const ClipperLib::Path& line, double units);

/// The regions grown (delta > 0) or shrunk (delta < 0) by |delta| grid steps, with round
/// corners polygonised to within `sagitta` grid steps of the circle.
IntPaths offsetRound(const IntPaths& a, double delta, double sagitta);

/// One connected region: an outer boundary and its holes.
struct IntRegion {
  ClipperLib::Path outer;
  IntPaths holes;
  IntPaths paths() const;
  bool contains(const ClipperLib::IntPoint& p) const;
};
/// Splits a set of paths into connected regions (outer + holes).
std::vector<IntRegion> regions(const IntPaths& paths);

/// True if a disk of `radius` (grid units) fits inside the region.
bool diskFits(const IntRegion& region, double radius);

}  // namespace capnmm
