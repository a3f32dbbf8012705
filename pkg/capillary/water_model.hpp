// SPDX-License-Identifier: MIT
// water_model.hpp: the water distribution at one meniscus radius r, and the forces it exerts.
//
// Stages of one evaluation (see doc/theory.md):
//  1. candidate pairs: bodies whose boxes, grown by r, overlap (uniform grid, never N^2);
//  2. menisci: crossings of the pair's CTs, concave and clear of every body (MeniscusSearch);
//  3. bridges: both menisci of a pair with the wetted stretches between them, or, for touching
//     and overlapping pairs, the half each meniscus closes down to the neck (Bridge);
//  4. fusion: a meniscus with a point inside another bridge is fused (no tension, not counted);
//     overlapping bridges form clusters united locally, so overlapping water counts once;
//  5. pores: the pore cells (PoreCells) joined by open throats form air pockets; a pocket that
//     no surviving meniscus borders and that no air disk of radius r fits in is filled; air
//     bubbles enclosed by fused menisci inside a pocket that still holds open air stay air;
//  6. forces: suction on each wetted boundary stretch, tension at each surviving contact line.
#pragma once

#include <memory>
#include <unordered_map>

#include "capillary/capillary_solver.hpp"
#include "capillary/meniscus_search.hpp"
#include "capillary/pore_cells.hpp"
#include "capillary/region_ops.hpp"

namespace capnmm {

/// Geometry shared by every evaluation for one set of bodies, plus the evaluation itself.
class WaterModel {
 public:
  WaterModel(const std::vector<CapillaryBody>& bodies, const CapillaryOptions& options);

  /// Water area at radius r [m^2] (stages 1-5).
  Real waterArea(Real radius) const;
  /// Full result at radius r (stages 1-6).
  CapillaryResult evaluate(Real radius) const;

  std::optional<Real> poreArea() const { return poreArea_; }
  Real lengthScale() const { return lengthScale_; }
  /// Median body size (bounding-box diagonal) [m].
  Real typicalSize() const { return typicalSize_; }

 private:
  struct Distribution {
    std::vector<Bridge> bridges;
    std::vector<std::vector<char>> fused;    ///< per bridge, per meniscus
    std::vector<std::vector<int>> clusters;  ///< bridges whose water overlaps
    Real area = 0;
    Real openArea = 0;              ///< of it, outside the enclosed pore space
    std::vector<IntRegion> filled;  ///< filled air pockets
    std::vector<char> filledCell;   ///< per pore cell: filled with water
    /// Bridge polygons, built on first use: fine for areas and output, coarse for pockets.
    mutable std::vector<Ring> fineRings, coarseRings;
  };
  const Ring& fineRing(const Distribution& d, int bridge) const;
  const Ring& coarseRing(const Distribution& d, int bridge) const;
  Distribution distribute(Real radius) const;
  Distribution distributeOnce(Real radius, std::vector<Bridge> bridges) const;
  /// Of a cluster's water, the part inside the cells that bodies enclose [m^2].
  Real enclosedPart(const Distribution& d, const std::vector<int>& cluster, Real area,
                    Real radius) const;
  /// Key of an unordered body pair.
  long long pairKey(int i, int j) const;
  const PairNeck& neck(int i, int j) const;
  std::vector<Bridge> findBridges(Real radius) const;
  void clusterOverlaps(Distribution& d) const;
  Real clusterArea(const Distribution& d, const std::vector<int>& cluster) const;
  IntPaths clusterWater(const Distribution& d, const std::vector<int>& cluster) const;
  /// Bodies other than its own two that reach into a bridge's region.
  std::vector<int> findIntruders(const Bridge& b) const;
  /// Cells whose air is one pocket (joined by throats no bridge closes).
  struct Pocket {
    std::vector<int> cells;
    std::vector<int> openThroats;
  };
  std::vector<Pocket> pockets(const Distribution& d) const;
  /// The pocket's air: its cells (and open throats) less the bridges' water; `holdsWater`
  /// (optional) tells whether some bridge's water lies in the pocket.
  IntPaths pocketAir(const Distribution& d, const Pocket& pocket, const AabbGrid& bridgeGrid,
                     bool fine, bool* holdsWater) const;
  bool anyDiskFits(const IntPaths& air, Real radius) const;
  /// A point on the air side of a meniscus, to find the pore cell it faces.
  ClipperLib::IntPoint airProbe(const Meniscus& m) const;
  void fillPores(Real radius, Distribution& d) const;
  /// True if the air disk of radius r that touches both bodies of a surviving meniscus meets no
  /// body and no other bridge: then its pore still holds an air disk of radius r.
  bool airDiskIsClear(int bridge, const Meniscus& m, const Distribution& d,
                      const AabbGrid& bridgeGrid, Real radius) const;
  /// True if the disk (o, r) meets no bridge other than `skip`.
  bool diskClearOfBridges(const Vec2& o, Real radius, const Distribution& d,
                          const AabbGrid& bridgeGrid, int skip) const;
  bool insideDomain(const Ring& ring) const;
  void addForces(const Distribution& d, Real radius, CapillaryResult& out) const;

  const std::vector<CapillaryBody>& bodies_;
  CapillaryOptions options_;
  std::vector<BoundaryWalk> walks_;
  std::unique_ptr<AabbGrid> bodyGrid_;
  std::unique_ptr<MeniscusSearch> search_;
  Real lengthScale_ = 0;
  Real typicalSize_ = 0;
  Aabb extent_;
  std::unique_ptr<IntegerFrame> frame_;
  IntPaths domain_, void_;
  std::unique_ptr<ConvexPolygon> domainShape_;
  std::unique_ptr<PoreCells> cells_;
  std::optional<Real> poreArea_;
  bool poreIsEnclosure_ = false;  ///< pore space = cells enclosed by bodies (no domain given)
  std::vector<long long> openingThroats_;  ///< pairs whose throat joins open and enclosed cells
  mutable std::unordered_map<long long, PairNeck> necks_;
};

}  // namespace capnmm
