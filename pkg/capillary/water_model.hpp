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
//  6. the free boundary closed (water_merge.cpp): where the water's free boundary still runs
//     over arcs that meet at cusps, one meniscus between its end bodies replaces them, water on
//     one body alone drains, air that meets one body alone or that no air disk of radius r
//     reaches fills;
//     no water is left in the contact band of two touching bodies;
//  7. forces (water_forces.hpp): from the boundary of the final water alone, suction on every
//     wetted piece, tension at both ends of every free piece; they balance (doc/theory.md §6).
#pragma once

#include <map>
#include <memory>
#include <unordered_map>

#include "capillary/capillary_solver.hpp"
#include "capillary/meniscus_search.hpp"
#include "capillary/pore_cells.hpp"
#include "capillary/region_ops.hpp"
#include "capillary/water_boundary.hpp"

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
  /// Water regions of one group of pieces in finalWater (regions and the same water as paths).
  struct GroupWater {
    std::vector<IntRegion> regions;
    IntPaths paths;
  };
  struct Distribution {
    std::vector<Bridge> bridges;
    std::vector<std::vector<char>> fused;    ///< per bridge, per meniscus
    std::vector<std::vector<int>> clusters;  ///< bridges whose water overlaps
    Real area = 0;
    Real openArea = 0;              ///< of it, outside the enclosed pore space
    std::vector<IntRegion> filled;  ///< filled air pockets
    std::vector<char> filledCell;   ///< per pore cell: filled with water
    std::vector<Meniscus> merged;   ///< menisci that replaced crossed ones (closeFreeBoundary)
    IntPaths drained;               ///< water taken out again (closeFreeBoundary)
    std::vector<char> joined;       ///< per bridge: water added next to it (closeFreeBoundary)
    std::optional<WaterBoundary> boundary;  ///< of the final water, once closeFreeBoundary has it
    /// Bridge polygons, built on first use: fine for areas and output, coarse for pockets.
    mutable std::vector<Ring> fineRings, coarseRings;
    /// Per cluster, its water before clipping to the domain (clusterWater), built on first use.
    mutable std::vector<std::optional<IntPaths>> clusterUnions;
    /// finalWater's groups, by the pieces they hold: stage 6 rounds change few of them.
    mutable std::map<std::vector<long long>, GroupWater> finalGroups;
  };
  const Ring& fineRing(const Distribution& d, int bridge) const;
  const Ring& coarseRing(const Distribution& d, int bridge) const;
  Distribution distribute(Real radius) const;
  Distribution distributeOnce(Real radius, std::vector<Bridge> bridges) const;
  /// Of a cluster's water, the part inside the cells that bodies enclose [m^2].
  Real enclosedPart(const Distribution& d, std::size_t cluster, Real area,
                    Real radius) const;
  /// The band between two bodies that touch within the contact tolerance (from one end of the
  /// contact to the other), on the frame's grid.
  ClipperLib::Path contactZone(int i, int j, const PairNeck& n) const;
  /// Key of an unordered body pair.
  long long pairKey(int i, int j) const;
  const PairNeck& neck(int i, int j) const;
  std::vector<Bridge> findBridges(Real radius) const;
  void clusterOverlaps(Distribution& d) const;
  /// Of d.clusters[cluster]:
  Real clusterArea(const Distribution& d, std::size_t cluster) const;
  /// A cluster's water: the union of its bridges less the bodies that intrude, clipped to the
  /// domain if `inDomain` (the union is kept in d.clusterUnions).
  IntPaths clusterWater(const Distribution& d, std::size_t cluster, bool inDomain = true) const;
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
  /// Appends the regions of filled water to d.filled, less slivers of round-off size (Clipper
  /// leaves them where regions touch; they are not water).
  void addFilled(const IntPaths& water, Distribution& d) const;
  /// True if the air disk of radius r that touches both bodies of a surviving meniscus meets no
  /// body and no other bridge: then its pore still holds an air disk of radius r.
  bool airDiskIsClear(int bridge, const Meniscus& m, const Distribution& d,
                      const AabbGrid& bridgeGrid, Real radius) const;
  /// True if the disk (o, r) meets no bridge other than `skip`.
  bool diskClearOfBridges(const Vec2& o, Real radius, const Distribution& d,
                          const AabbGrid& bridgeGrid, int skip) const;
  bool insideDomain(const Ring& ring) const;
  /// True if the cluster is one bridge that nothing else touches: it is its own water region.
  bool standsAlone(const Distribution& d, const std::vector<int>& cluster) const;
  /// Every water region, whole (not clipped to the domain), on the frame's grid.
  struct FinalWater {
    std::vector<IntRegion> regions;
    IntPaths paths;  ///< the same water as paths (bridges that stand alone not united)
  };
  FinalWater finalWater(const Distribution& d) const;
  /// Marks the bridges near some added water as no longer standing alone.
  void joinBridgesNear(const IntPaths& region, Distribution& d) const;
  /// Adds a region to the water (fills it) or takes it out (drains it), with its area.
  void changeWater(const IntPaths& region, bool adds, Distribution& d) const;
  /// The menisci of every bridge and the merged ones.
  std::vector<Meniscus> allMenisci(const Distribution& d) const;
  /// Of some water, the part inside the cells that bodies enclose [m^2].
  Real enclosedArea(const IntPaths& water) const;
  /// Water added or drained where a free chain over crossed arcs is closed by one meniscus.
  struct WaterChange {
    std::optional<Meniscus> meniscus;  ///< the new meniscus (none: the chain's region goes)
    IntPaths region;                   ///< the water added or drained
    bool adds = true;                  ///< the region fills (air beside the chain) or drains
    Real area = 0;                     ///< of the region between old and new boundary [m^2]
  };
  /// Boundary parameter of a point on a body's boundary [m].
  Real boundaryParameter(int body, const Vec2& p) const;
  /// Appends the vertices strictly between two boundary parameters of a body.
  void appendWalk(Ring& ring, int body, Real from, Real to, bool clockwise) const;
  /// The region a ring closes beside a chain, if it is simple and overlaps no body.
  std::optional<WaterChange> checkedChange(const Ring& ring, const IntPaths& water) const;
  /// The meniscus from the chain's first body to its last that replaces it.
  std::optional<WaterChange> mergeChain(const FreeChain& chain,
                                        const std::vector<const Meniscus*>& known,
                                        const IntPaths& water, Real radius) const;
  /// A chain from a body back to it: the water it closes drains, or the air fills.
  std::optional<WaterChange> singleBodyChange(const FreeChain& chain, const IntPaths& water) const;
  /// Of some air, the part that air disks of radius r (meeting each body at its contact angle)
  /// reach without entering the water.
  IntPaths reachedAir(const IntPaths& air, const IntPaths& water, Real radius) const;
  /// Fills the air beside the chains that no air disk of radius r reaches (as a pocket without
  /// room for one fills); true if some was filled.
  bool fillAirWithoutDisk(const std::vector<const FreeChain*>& chains, const IntPaths& water,
                          Real radius, Distribution& d) const;
  /// Stage 6: closes every free chain over crossed arcs by one meniscus (or drains or fills
  /// what a chain from a body back to itself closes), until every free chain is a meniscus.
  void closeFreeBoundary(Real radius, Distribution& d) const;
  void addForces(const Distribution& d, Real radius, CapillaryResult& out) const;

  const std::vector<CapillaryBody>& bodies_;
  CapillaryOptions options_;
  std::vector<BoundaryWalk> walks_;
  std::unique_ptr<AabbGrid> bodyGrid_;
  std::unique_ptr<MeniscusSearch> search_;
  Real lengthScale_ = 0;
  Real typicalSize_ = 0;
  Real sliverArea_ = 0;  ///< water regions of less area are round-off [m^2]
  Aabb extent_;
  std::unique_ptr<IntegerFrame> frame_;
  IntPaths domain_, void_;
  IntPaths contactCuts_;  ///< slits across the ends of every contact: air does not pass there
  /// Per contact, its zone and a band of a slit's width along both faces: never water.
  std::vector<IntPaths> contactBands_;
  std::unique_ptr<AabbGrid> bandGrid_;  ///< over the contact bands' boxes
  IntPaths bodyPaths_;                  ///< each body on the frame's grid
  std::unique_ptr<ConvexPolygon> domainShape_;
  std::unique_ptr<PoreCells> cells_;
  std::optional<Real> poreArea_;
  bool poreIsEnclosure_ = false;  ///< pore space = cells enclosed by bodies (no domain given)
  std::vector<long long> openingThroats_;  ///< pairs whose throat joins open and enclosed cells
  mutable std::unordered_map<long long, PairNeck> necks_;
};

}  // namespace capnmm
