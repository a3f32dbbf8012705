// SPDX-License-Identifier: MIT
// meniscus_search.hpp: places the menisci of one body pair by crossing their centre trajectories,
// then keeps the concave ones whose arc cuts no body.
#pragma once

#include <optional>
#include <vector>

#include "capillary/bridge_region.hpp"
#include "capillary/centre_trajectory.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

/// Meniscus search over a fixed set of bodies (the grid answers "which bodies are near").
class MeniscusSearch {
 public:
  MeniscusSearch(const std::vector<CapillaryBody>& bodies, const std::vector<BoundaryWalk>& walks,
                 const AabbGrid& bodyGrid, Real lengthScale);

  /// The meniscus whose contact on `first` uses the clockwise CT variant and whose contact on
  /// `second` uses the anticlockwise one, nearest the neck.
  std::optional<Meniscus> find(int first, int second, Real radius,
                               const std::vector<CtPiece>& firstClockwise,
                               const std::vector<CtPiece>& secondAnticlockwise,
                               const PairNeck& neck) const;

  /// The meniscus at a crossing of `first`'s clockwise CT with `second`'s anticlockwise one.
  Meniscus meniscusAt(int first, int second, Real radius,
                      const std::vector<CtPiece>& firstClockwise,
                      const std::vector<CtPiece>& secondAnticlockwise,
                      const CtCrossing& crossing) const;

  /// True if the arc (clockwise from `start` by `sweep`) enters no body and its ends lie inside
  /// no body other than their own.
  bool arcIsClear(const Vec2& centre, Real radius, Real start, Real sweep, int first,
                  const Vec2& pointFirst, int second, const Vec2& pointSecond) const;

 private:
  Real contactParameter(int body, const CtPiece& piece, const Vec2& point) const;

  const std::vector<CapillaryBody>& bodies_;
  const std::vector<BoundaryWalk>& walks_;
  const AabbGrid& grid_;
  Real lengthScale_;
};

}  // namespace capnmm
