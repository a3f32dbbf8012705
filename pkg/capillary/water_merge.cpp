// SPDX-License-Identifier: MIT
// water_merge.cpp: WaterModel's stage 6, closing the free boundary. Where the water's free
// boundary runs from a contact line on body a over arcs that meet at corners to a contact line
// on body b, no interface of radius r is in equilibrium; the water is changed until every free
// piece is one meniscus (doc/theory.md §5, "Closing the free boundary").
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "capillary/union_find.hpp"
#include "capillary/water_forces.hpp"
#include "capillary/water_model.hpp"
#include "geometry/aabb_grid.hpp"
#include "geometry/circle_geometry.hpp"

namespace capnmm {

namespace {

// Largest number of merge rounds (each round can expose new cusps next to the ones it closed).
constexpr int kMergeRounds = 16;

const Meniscus* contactAt(const std::vector<const Meniscus*>& menisci, const Vec2& p, bool first,
                          int body, Real tolerance) {
  for (const Meniscus* m : menisci) {
    if ((first ? m->first : m->second) != body) continue;
    if (((first ? m->pointFirst : m->pointSecond) - p).norm() <= tolerance) return m;
  }
  return nullptr;
}

}  // namespace

bool WaterModel::standsAlone(const Distribution& d, const std::vector<int>& cluster) const {
  if (cluster.size() != 1) return false;
  const int k = cluster.front();
  const Bridge& b = d.bridges[static_cast<std::size_t>(k)];
  const auto& fused = d.fused[static_cast<std::size_t>(k)];
  return b.intruders.empty() && !b.acrossGap && !d.joined[static_cast<std::size_t>(k)] &&
         std::none_of(fused.begin(), fused.end(), [](char f) { return f; });
}

WaterModel::FinalWater WaterModel::finalWater(const Distribution& d) const {
  // A bridge alone in its cluster, with every meniscus free, is its own region; the rest of the
  // water is united, its throat slits and round-off seams closed (they are not air), and no
  // water is left inside a body, in a contact band or where stage 6 drained it. Pieces farther
  // apart than the closing reaches are united group by group, and each group's result is kept
  // for the next round: a round changes the water in a few groups only.
  struct Piece {
    long long key;   ///< kind (kClusterKind, ...) and index: what the piece is
    IntPaths paths;  ///< its water, or the water it takes out
    bool takes;      ///< drained water, subtracted
    Aabb box;        ///< grown by the reach of the closing [m]
  };
  constexpr long long kClusterKind = 0, kFilledKind = 1LL << 40, kDrainedKind = 2LL << 40,
                      kAloneKind = 3LL << 40;
  // The closing grows by twice the slit half width with mitred corners (at most twice that),
  // so pieces whose boxes are farther apart than four times it stay apart; a margin on top.
  const Real reach = 8 * kThroatSlitHalfWidth / frame_->toUnits(1);
  std::vector<Piece> pieces;
  auto addPiece = [&](long long key, IntPaths paths, bool takes) {
    if (paths.empty()) return;
    const Aabb box = frame_->box(paths).inflated(reach);
    pieces.push_back({key, std::move(paths), takes, box});
  };
  FinalWater out;
  auto emit = [&](const GroupWater& g) {
    out.regions.insert(out.regions.end(), g.regions.begin(), g.regions.end());
    out.paths.insert(out.paths.end(), g.paths.begin(), g.paths.end());
  };
  for (std::size_t c = 0; c < d.clusters.size(); ++c) {
    const std::vector<int>& cluster = d.clusters[c];
    if (!standsAlone(d, cluster)) {
      addPiece(kClusterKind + static_cast<long long>(c), clusterWater(d, c, false), false);
      continue;
    }
    // A half bridge's arc may bulge across its neck, and its ring cross itself: its regions
    // are those of the ring's union (one Clipper pass).
    auto [it, fresh] = d.finalGroups.try_emplace({kAloneKind + static_cast<long long>(c)});
    if (fresh)
      for (IntRegion& r : regions({frame_->toPath(fineRing(d, cluster.front()))})) {
        for (auto& p : r.paths()) it->second.paths.push_back(std::move(p));
        it->second.regions.push_back(std::move(r));
      }
    emit(it->second);
  }
  for (std::size_t i = 0; i < d.filled.size(); ++i)
    addPiece(kFilledKind + static_cast<long long>(i), d.filled[i].paths(), false);
  for (std::size_t i = 0; i < d.drained.size(); ++i)
    addPiece(kDrainedKind + static_cast<long long>(i), {d.drained[i]}, true);

  // Groups: pieces joined through overlapping grown boxes, in the order of their first piece.
  std::vector<Aabb> boxes;
  for (const Piece& p : pieces) boxes.push_back(p.box);
  std::vector<int> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), 0);
  if (!pieces.empty())
    for (auto [i, j] : AabbGrid(boxes, suggestedCellSize(boxes, 0)).overlappingPairs())
      join(parent, i, j);
  for (const std::vector<int>& group : groups(parent)) {
    std::vector<long long> key;
    for (int i : group) key.push_back(pieces[static_cast<std::size_t>(i)].key);
    auto [it, fresh] = d.finalGroups.try_emplace(std::move(key));
    if (fresh) {
      IntPaths water, taken;
      // The bodies and contact bands near a piece of water (the group's box can span many).
      std::vector<int> bodies, bands;
      for (int i : group) {
        const Piece& p = pieces[static_cast<std::size_t>(i)];
        IntPaths& to = p.takes ? taken : water;
        to.insert(to.end(), p.paths.begin(), p.paths.end());
        if (p.takes) continue;
        for (int k : bodyGrid_->query(p.box)) bodies.push_back(k);
        for (int k : bandGrid_->query(p.box)) bands.push_back(k);
      }
      if (water.empty()) continue;  // drained water alone
      for (auto* ids : {&bodies, &bands}) {
        std::sort(ids->begin(), ids->end());
        ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
      }
      for (int k : bodies) taken.push_back(bodyPaths_[static_cast<std::size_t>(k)]);
      for (int k : bands) {
        const IntPaths& band = contactBands_[static_cast<std::size_t>(k)];
        taken.insert(taken.end(), band.begin(), band.end());
      }
      it->second.paths = subtract(closeGaps(unite(water), 2 * kThroatSlitHalfWidth), taken);
      it->second.regions = regions(it->second.paths);
    }
    emit(it->second);
  }
  return out;
}

void WaterModel::joinBridgesNear(const IntPaths& region, Distribution& d) const {
  const Aabb box = frame_->box(region);
  for (std::size_t k = 0; k < d.bridges.size(); ++k)
    if (d.bridges[k].box.overlaps(box.inflated(1e-9 * lengthScale_))) d.joined[k] = 1;
}

void WaterModel::changeWater(const IntPaths& region, bool adds, Distribution& d) const {
  const Real area = frame_->area(domainShape_ ? intersect(region, domain_) : region);
  const Real open = poreIsEnclosure_ ? area - enclosedArea(region) : 0;
  const Real sign = adds ? 1 : -1;
  d.area += sign * area;
  d.openArea += sign * open;
  if (!adds) {
    d.drained.insert(d.drained.end(), region.begin(), region.end());
    return;
  }
  joinBridgesNear(region, d);
  addFilled(region, d);
}

Real WaterModel::enclosedArea(const IntPaths& water) const {
  IntPaths enclosed;
  for (int c : cells_->cellsNear(frame_->box(water))) {
    const PoreCell& cell = cells_->cells()[static_cast<std::size_t>(c)];
    if (!cell.open)
      for (const auto& p : cell.region.paths()) enclosed.push_back(p);
  }
  return enclosed.empty() ? 0 : frame_->area(intersect(water, enclosed));
}

std::vector<Meniscus> WaterModel::allMenisci(const Distribution& d) const {
  std::vector<Meniscus> out = d.merged;
  for (const Bridge& b : d.bridges) out.insert(out.end(), b.menisci.begin(), b.menisci.end());
  return out;
}

Real WaterModel::boundaryParameter(int body, const Vec2& p) const {
  const ConvexPolygon& shape = bodies_[static_cast<std::size_t>(body)].shape;
  std::size_t best = 0;
  Real bestDistance = std::numeric_limits<Real>::infinity();
  for (std::size_t e = 0; e < shape.size(); ++e) {
    const Vec2 a = shape.vertex(e), d = shape.vertex(e + 1) - a;
    const Real t = std::clamp((p - a).dot(d) / d.squaredNorm(), Real(0), Real(1));
    const Real distance = (a + t * d - p).norm();
    if (distance < bestDistance) bestDistance = distance, best = e;
  }
  return walks_[static_cast<std::size_t>(body)].atEdgePoint(best, p);
}

void WaterModel::appendWalk(Ring& ring, int body, Real from, Real to, bool clockwise) const {
  const BoundaryWalk& w = walks_[static_cast<std::size_t>(body)];
  if (clockwise) {
    for (std::size_t v : w.verticesClockwise(from, to)) ring.push_back(w.vertex(v));
  } else {
    const auto back = w.verticesClockwise(to, from);
    for (auto it = back.rbegin(); it != back.rend(); ++it) ring.push_back(w.vertex(*it));
  }
}

std::optional<WaterModel::WaterChange> WaterModel::checkedChange(const Ring& ring,
                                                                 const IntPaths& water) const {
  // Left of the chain (the ring anticlockwise) is water to drain, right of it air to fill.
  const Real signed_ = signedArea(ring);
  if (!(std::abs(signed_) > 0)) return std::nullopt;
  const IntPaths region = {frame_->toPath(ring)};
  const IntPaths whole = unite(region);
  const Real area = frame_->area(whole);
  if (std::abs(area - std::abs(signed_)) > 1e-9 * std::abs(signed_)) return std::nullopt;
  Aabb box{ring.front(), ring.front()};
  for (const Vec2& p : ring) box.include(p);
  IntPaths solids;
  for (int k : bodyGrid_->query(box))
    solids.push_back(bodyPaths_[static_cast<std::size_t>(k)]);
  if (!solids.empty() && frame_->area(intersect(whole, solids)) > 1e-9 * area) return std::nullopt;
  WaterChange change;
  change.adds = signed_ < 0;
  change.area = area;
  if (change.adds) {
    change.region = subtract(whole, water);
  } else {
    // Only water can drain.
    if (frame_->area(subtract(whole, water)) > 1e-9 * area) return std::nullopt;
    change.region = whole;
  }
  return change;
}

std::optional<WaterModel::WaterChange> WaterModel::mergeChain(
    const FreeChain& chain, const std::vector<const Meniscus*>& known, const IntPaths& water,
    Real radius) const {
  const int a = chain.startBody, b = chain.endBody;
  if (a < 0 || a == b) return std::nullopt;
  const auto& bodyA = bodies_[static_cast<std::size_t>(a)];
  const auto& bodyB = bodies_[static_cast<std::size_t>(b)];
  if (!(bodyA.contactAngle < kPi) || !(bodyB.contactAngle < kPi)) return std::nullopt;
  const Real tolerance = 1e-10 * lengthScale_;
  const Meniscus* from = contactAt(known, chain.points.front(), true, a, tolerance);
  const Meniscus* to = contactAt(known, chain.points.back(), false, b, tolerance);
  if (!from || !to) return std::nullopt;
  const BoundaryWalk& wa = walks_[static_cast<std::size_t>(a)];
  const BoundaryWalk& wb = walks_[static_cast<std::size_t>(b)];
  const auto cw = centreTrajectory(bodyA.shape, radius, bodyA.contactAngle, CtVariant::Clockwise);
  const auto ccw =
      centreTrajectory(bodyB.shape, radius, bodyB.contactAngle, CtVariant::Anticlockwise);
  std::optional<WaterChange> best;
  for (const CtCrossing& c : crossings(cw, ccw, 1e-10 * lengthScale_)) {
    const Vec2 dF = c.pointFirst - c.centre, dS = c.pointSecond - c.centre;
    const Real start = std::atan2(dF.y(), dF.x());
    const Real sweep = wrapTwoPi(start - std::atan2(dS.y(), dS.x()));
    if (sweep <= 1e-9) continue;
    if (!search_->arcIsClear(c.centre, radius, start, sweep, a, c.pointFirst, b, c.pointSecond))
      continue;
    const Meniscus m = search_->meniscusAt(a, b, radius, cw, ccw, c);
    // Filling moves the contacts outwards (behind the old one on a, ahead of it on b), draining
    // moves them inwards; a meniscus that does one on a and the other on b is not the chain's.
    const bool fillsA = wa.ccwDistance(m.sFirst, from->sFirst) < 0.5 * wa.perimeter();
    const bool fillsB = wb.ccwDistance(to->sSecond, m.sSecond) < 0.5 * wb.perimeter();
    if (fillsA != fillsB) continue;
    // Round the changed region: the chain, over b to the new contact, back along the new
    // meniscus, over a to the chain's start.
    Ring ring = chain.points;
    appendWalk(ring, b, to->sSecond, m.sSecond, !fillsB);
    ring.push_back(m.pointSecond);
    const auto arc =
        areaPreservingArcInterior(m.centre, radius, m.startAngle, m.sweep, options_.arcAngleStep);
    ring.insert(ring.end(), arc.rbegin(), arc.rend());
    ring.push_back(m.pointFirst);
    appendWalk(ring, a, m.sFirst, from->sFirst, !fillsA);
    auto change = checkedChange(ring, water);
    if (!change || change->adds != fillsA || (best && change->area >= best->area)) continue;
    change->meniscus = m;
    best = std::move(change);
  }
  return best;
}

std::optional<WaterModel::WaterChange> WaterModel::singleBodyChange(const FreeChain& chain,
                                                                    const IntPaths& water) const {
  // A chain from body a back to a closes, with a's boundary, either water that touches no
  // other body or air bounded by arcs that meet a alone: neither holds a meniscus of radius r
  // (no concave arc runs from a convex body to itself), so the water drains or the air fills.
  const int a = chain.startBody;
  const Real sA = boundaryParameter(a, chain.points.front());
  const Real sB = boundaryParameter(a, chain.points.back());
  const Vec2 centroid = bodies_[static_cast<std::size_t>(a)].shape.centroid();
  std::optional<WaterChange> best;
  for (bool clockwise : {true, false}) {
    Ring ring = chain.points;
    appendWalk(ring, a, sB, sA, clockwise);
    if (insideRing(ring, centroid)) continue;
    auto change = checkedChange(ring, water);
    if (change && (!best || change->area < best->area)) best = std::move(change);
  }
  return best;
}

void WaterModel::closeFreeBoundary(Real radius, Distribution& d) const {
  const Real tolerance = 1e-10 * lengthScale_;
  // Filling the air that no disk reaches changes no disk's reach: a second fill, with nothing
  // merged in between, would only fill what the polygonised reach misses.
  bool filledAir = false;
  for (int round = 0; round < kMergeRounds; ++round) {
    if (std::all_of(d.clusters.begin(), d.clusters.end(),
                    [&](const auto& c) { return standsAlone(d, c); }) &&
        d.filled.empty())
      return;  // every region is one bridge bounded by its own menisci
    const FinalWater final = finalWater(d);
    const IntPaths& water = final.paths;
    WaterBoundary boundary =
        splitWaterBoundary(final.regions, *frame_, bodies_, *bodyGrid_, tolerance);
    const std::vector<Meniscus> menisci = allMenisci(d);
    std::vector<const Meniscus*> known;
    for (const Meniscus& m : menisci) known.push_back(&m);
    CapillaryResult scratch;
    const auto unbalanced =
        addWaterForces(boundary, menisci, bodies_, radius, options_.surfaceTension,
                       options_.contactTolerance, tolerance, scratch);
    bool changed = false;
    std::vector<const FreeChain*> stuck;
    for (const UnbalancedChain& u : unbalanced) {
      auto change = u.chain.startBody >= 0 && u.chain.startBody == u.chain.endBody
                        ? singleBodyChange(u.chain, water)
                        : mergeChain(u.chain, known, water, radius);
      if (!change || change->region.empty()) {
        stuck.push_back(&u.chain);
        continue;
      }
      changeWater(change->region, change->adds, d);
      if (change->meniscus) d.merged.push_back(*change->meniscus);
      changed = true;
    }
    if (changed) {
      filledAir = false;
      continue;
    }
    if (stuck.empty() || filledAir || !fillAirWithoutDisk(stuck, water, radius, d)) {
      d.boundary = std::move(boundary);
      return;
    }
    filledAir = true;
  }
}

IntPaths WaterModel::reachedAir(const IntPaths& air, const IntPaths& water, Real radius) const {
  // Centres of air disks of radius r: at least r from the water and r cos(theta) from each body
  // (a disk meets a flat face at theta when its centre is that far off it).
  const double units = frame_->toUnits(radius), sagitta = 2e-5 * units;
  const Aabb box = frame_->box(air).inflated(2 * radius);
  IntPaths keepOut;
  for (int k : bodyGrid_->query(box)) {
    const double reach =
        units * std::max(std::cos(bodies_[static_cast<std::size_t>(k)].contactAngle), 1e-3);
    for (auto& p : offsetRound({bodyPaths_[static_cast<std::size_t>(k)]}, reach, sagitta))
      keepOut.push_back(std::move(p));
  }
  const IntPaths window = {
      frame_->toPath({box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi, Vec2(box.lo.x(), box.hi.y())})};
  for (auto& p : offsetRound(intersect(water, window), units, sagitta))
    keepOut.push_back(std::move(p));
  const IntPaths centres = subtract(air, unite(keepOut));
  if (centres.empty()) return {};
  return intersect(offsetRound(centres, units, sagitta), air);
}

bool WaterModel::fillAirWithoutDisk(const std::vector<const FreeChain*>& chains,
                                    const IntPaths& water, Real radius, Distribution& d) const {
  // The air beside the chains, sealed at the contacts: what air disks of radius r do not reach
  // of it next to a chain is water.
  IntPaths barrier = water;
  barrier.insert(barrier.end(), contactCuts_.begin(), contactCuts_.end());
  const std::vector<IntRegion> air = regions(subtract(void_, unite(barrier)));
  const Real step = 4 * kThroatSlitHalfWidth / frame_->toUnits(1);
  // True if a point just right of some edge of a chain (on its air side) lies in the region.
  auto besideChain = [&](const IntRegion& region) {
    for (const FreeChain* chain : chains)
      for (std::size_t i = 1; i < chain->points.size(); ++i) {
        const Vec2 p = chain->points[i - 1], q = chain->points[i];
        if ((q - p).norm() <= 2 * step) continue;
        if (region.contains(frame_->toInt(0.5 * (p + q) + perpRight(q - p).normalized() * step)))
          return true;
      }
    return false;
  };
  bool filled = false;
  for (const IntRegion& a : air) {
    if (!besideChain(a)) continue;
    const IntPaths whole = a.paths();
    const IntPaths reached = reachedAir(whole, water, radius);
    for (IntRegion& piece : regions(reached.empty() ? whole : subtract(whole, reached))) {
      if (!besideChain(piece)) continue;
      changeWater(piece.paths(), true, d);
      filled = true;
    }
  }
  return filled;
}

}  // namespace capnmm
