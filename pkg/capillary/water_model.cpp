// SPDX-License-Identifier: MIT
#include "capillary/water_model.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "capillary/union_find.hpp"
#include "capillary/water_forces.hpp"

namespace capnmm {

namespace {

bool wettable(const CapillaryBody& b) { return b.contactAngle < kPi; }

PairNeck swapped(const PairNeck& n) {
  PairNeck s = n;
  for (auto& p : s.points) {
    std::swap(p.onFirst, p.onSecond), std::swap(p.sFirst, p.sSecond);
    // Where the contact opens along one body it closes along the other.
    if (n.overlapping) p.opensOnFirst = !p.opensOnFirst;
  }
  return s;
}

}  // namespace

WaterModel::WaterModel(const std::vector<CapillaryBody>& bodies, const CapillaryOptions& options)
    : bodies_(bodies), options_(options) {
  std::vector<Aabb> boxes;
  walks_.reserve(bodies_.size());
  for (const auto& b : bodies_) {
    walks_.emplace_back(b.shape);
    boxes.push_back(b.shape.aabb());
  }
  Aabb all = boxes.front();
  for (const auto& b : boxes) all.include(b);
  lengthScale_ = (all.hi - all.lo).norm();
  const Real cell = suggestedCellSize(boxes, 1e-6 * lengthScale_);
  typicalSize_ = cell;
  sliverArea_ = 1e-12 * typicalSize_ * typicalSize_;
  bodyGrid_ = std::make_unique<AabbGrid>(boxes, cell);
  search_ = std::make_unique<MeniscusSearch>(bodies_, walks_, *bodyGrid_, lengthScale_);

  // Water may sit anywhere in a margin around the bodies (and the domain); the air that reaches
  // the margin's border is the open outside. A domain only counts water and pore area: it is a
  // window, not a wall.
  Aabb reach = all;
  if (options_.domain) {
    domainShape_ = std::make_unique<ConvexPolygon>(*options_.domain, "domain");
    reach.include(domainShape_->aabb());
  }
  extent_ = reach.inflated(0.5 * lengthScale_);
  frame_ = std::make_unique<IntegerFrame>(extent_);
  if (domainShape_) domain_ = {frame_->toPath(domainShape_->vertices())};
  const IntPaths margin = {frame_->toPath({extent_.lo, Vec2(extent_.hi.x(), extent_.lo.y()),
                                           extent_.hi, Vec2(extent_.lo.x(), extent_.hi.y())})};
  for (const auto& b : bodies_) bodyPaths_.push_back(frame_->toPath(b.shape.vertices()));
  void_ = subtract(margin, bodyPaths_);

  // Throats: neighbours (within half a typical body size) that do not overlap; touching ones
  // too, since a gap of round-off width would otherwise join two pores.
  std::vector<Aabb> grown;
  for (const auto& b : boxes) grown.push_back(b.inflated(0.5 * cell));
  std::vector<PairNeck> gaps;
  std::vector<std::pair<int, int>> gapPairs;
  std::vector<Aabb> bandBoxes;
  for (auto [i, j] : AabbGrid(grown, cell).overlappingPairs()) {
    const PairNeck& n = neck(i, j);
    if (!n.overlapping) gaps.push_back(n), gapPairs.emplace_back(i, j);
    // Where bodies touch, no air passes: a cut across each end of the contact.
    if (n.overlapping || n.gap <= 1e-12 * lengthScale_) {
      const Vec2 across = bodies_[static_cast<std::size_t>(j)].shape.centroid() -
                          bodies_[static_cast<std::size_t>(i)].shape.centroid();
      for (const NeckPoint& p : n.points)
        contactCuts_.push_back(slitAcross(p.onFirst, p.onSecond, across, *frame_));
    }
    if (n.overlapping && n.points.size() == 2) {
      const ClipperLib::Path zone = contactZone(i, j, n);
      // Faces that coincide bound a zone of no area, and round-off may leave a sliver of water
      // there: the band also covers both faces to the width of a throat slit.
      IntPaths band = thicken(zone, 2 * kThroatSlitHalfWidth);
      band.push_back(zone);
      contactBands_.push_back(unite(band));
      bandBoxes.push_back(frame_->box(contactBands_.back()));
    }
  }
  // The band between faces closer than the contact tolerance is neither water nor air.
  bandGrid_ =
      std::make_unique<AabbGrid>(bandBoxes, suggestedCellSize(bandBoxes, 1e-6 * lengthScale_));
  if (!contactBands_.empty()) {
    IntPaths bands;
    for (const IntPaths& band : contactBands_) bands.insert(bands.end(), band.begin(), band.end());
    void_ = subtract(void_, unite(bands));
  }
  cells_ = std::make_unique<PoreCells>(bodies_, gaps, gapPairs, void_, *frame_, extent_);

  if (options_.poreArea) {
    poreArea_ = options_.poreArea;
  } else if (options_.domain) {
    poreArea_ = frame_->area(intersect(void_, domain_));
  } else {
    // Box interior: the cells that do not reach the open outside.
    Real enclosed = 0;
    for (const auto& c : cells_->cells())
      if (!c.open) enclosed += c.area;
    if (enclosed > 0) poreArea_ = enclosed, poreIsEnclosure_ = true;
    for (const Throat& t : cells_->throats())
      if (t.cellA >= 0 && t.cellB >= 0 &&
          cells_->cells()[static_cast<std::size_t>(t.cellA)].open !=
              cells_->cells()[static_cast<std::size_t>(t.cellB)].open)
        openingThroats_.push_back(pairKey(t.first, t.second));
    std::sort(openingThroats_.begin(), openingThroats_.end());
  }
}

ClipperLib::Path WaterModel::contactZone(int i, int j, const PairNeck& n) const {
  // Between the two ends of the contact: along i's boundary the short way, back along j's.
  const NeckPoint& a = n.points[0];
  const NeckPoint& b = n.points[1];
  const BoundaryWalk& wi = walks_[static_cast<std::size_t>(i)];
  const BoundaryWalk& wj = walks_[static_cast<std::size_t>(j)];
  Ring ring = {a.onFirst};
  appendWalk(ring, i, a.sFirst, b.sFirst,
             wi.ccwDistance(b.sFirst, a.sFirst) < wi.ccwDistance(a.sFirst, b.sFirst));
  ring.push_back(b.onFirst);
  ring.push_back(b.onSecond);
  appendWalk(ring, j, b.sSecond, a.sSecond,
             wj.ccwDistance(a.sSecond, b.sSecond) < wj.ccwDistance(b.sSecond, a.sSecond));
  ring.push_back(a.onSecond);
  if (signedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
  return frame_->toPath(ring);
}

long long WaterModel::pairKey(int i, int j) const {
  return static_cast<long long>(std::min(i, j)) * static_cast<long long>(bodies_.size()) +
         std::max(i, j);
}

const PairNeck& WaterModel::neck(int i, int j) const {
  const long long key = static_cast<long long>(i) * static_cast<long long>(bodies_.size()) + j;
  auto it = necks_.find(key);
  if (it != necks_.end()) return it->second;
  const auto& a = bodies_[static_cast<std::size_t>(i)].shape;
  const auto& b = bodies_[static_cast<std::size_t>(j)].shape;
  return necks_
      .emplace(key, computeNeck(a, walks_[static_cast<std::size_t>(i)], b,
                                walks_[static_cast<std::size_t>(j)], options_.contactTolerance))
      .first->second;
}

std::vector<Bridge> WaterModel::findBridges(Real radius) const {
  std::vector<Aabb> grown;
  grown.reserve(bodies_.size());
  for (const auto& b : bodies_) grown.push_back(b.shape.aabb().inflated(radius));
  const AabbGrid pairGrid(grown, suggestedCellSize(grown, radius));
  std::vector<std::vector<CtPiece>> cw(bodies_.size()), ccw(bodies_.size());
  auto ct = [&](int b, CtVariant v) -> const std::vector<CtPiece>& {
    auto& slot = (v == CtVariant::Clockwise ? cw : ccw)[static_cast<std::size_t>(b)];
    const auto& body = bodies_[static_cast<std::size_t>(b)];
    if (slot.empty()) slot = centreTrajectory(body.shape, radius, body.contactAngle, v);
    return slot;
  };
  const Real touching = 1e-9 * radius;
  std::vector<Bridge> bridges;
  for (auto [i, j] : pairGrid.overlappingPairs()) {
    const auto& bi = bodies_[static_cast<std::size_t>(i)];
    const auto& bj = bodies_[static_cast<std::size_t>(j)];
    if (!wettable(bi) || !wettable(bj)) continue;
    const PairNeck& n = neck(i, j);
    if (n.gap > 2 * radius) continue;
    const PairNeck back = swapped(n);
    const auto one = search_->find(i, j, radius, ct(i, CtVariant::Clockwise),
                                   ct(j, CtVariant::Anticlockwise), n);
    const auto two = search_->find(j, i, radius, ct(j, CtVariant::Clockwise),
                                   ct(i, CtVariant::Anticlockwise), back);
    const BoundaryWalk& wi = walks_[static_cast<std::size_t>(i)];
    const BoundaryWalk& wj = walks_[static_cast<std::size_t>(j)];
    const bool gap = !n.overlapping && n.gap > touching;
    if (gap && one && two)
      if (auto b = fullBridge(*one, *two, wi, wj)) {
        bridges.push_back(std::move(*b));
        continue;
      }
    // Halves closed at the neck: where the bodies touch or overlap; across a gap when the twin
    // is missing (blocked, or still crossing it below the bridging radius), on condition that
    // the pore across the neck fills (distribute() checks it).
    if (one)
      if (auto b = halfBridge(*one, wi, wj, n, gap)) bridges.push_back(std::move(*b));
    if (two)
      if (auto b = halfBridge(*two, wj, wi, back, gap)) bridges.push_back(std::move(*b));
  }
  for (Bridge& b : bridges) b.intruders = findIntruders(b);
  return bridges;
}

namespace {

// Stretches that meet end to end (two half bridges at a corner where three bodies meet) touch
// exactly in exact arithmetic: within `tolerance` [m] they overlap, as the water they bound is
// united anyway.
bool stretchesOverlap(const WetStretch& a, const WetStretch& b, const BoundaryWalk& w,
                      Real tolerance) {
  return w.ccwDistance(a.start, b.start) < a.length + tolerance ||
         w.ccwDistance(b.start, a.start) < b.length + tolerance;
}

bool meniscusInside(const Meniscus& m, const Bridge& other) {
  return std::any_of(m.arcSamples.begin(), m.arcSamples.end(),
                     [&](const Vec2& p) { return other.contains(p); });
}

}  // namespace

void WaterModel::clusterOverlaps(Distribution& d) const {
  const auto& bridges = d.bridges;
  d.fused.clear();
  for (const auto& b : bridges) d.fused.emplace_back(b.menisci.size(), 0);
  std::vector<int> parent(bridges.size());
  std::iota(parent.begin(), parent.end(), 0);
  if (!bridges.empty()) {
    std::vector<Aabb> boxes;
    for (const auto& b : bridges) boxes.push_back(b.box);
    const AabbGrid grid(boxes, suggestedCellSize(boxes, 1e-9 * lengthScale_));
    for (int k = 0; k < static_cast<int>(bridges.size()); ++k) {
      const Bridge& a = bridges[static_cast<std::size_t>(k)];
      for (int g : grid.query(a.box)) {
        if (g <= k) continue;
        const Bridge& b = bridges[static_cast<std::size_t>(g)];
        bool overlap = false;
        auto& fusedA = d.fused[static_cast<std::size_t>(k)];
        auto& fusedB = d.fused[static_cast<std::size_t>(g)];
        for (std::size_t m = 0; m < a.menisci.size(); ++m)
          if (meniscusInside(a.menisci[m], b)) fusedA[m] = 1, overlap = true;
        for (std::size_t m = 0; m < b.menisci.size(); ++m)
          if (meniscusInside(b.menisci[m], a)) fusedB[m] = 1, overlap = true;
        // Two menisci that cross enter each other's water, however close to their ends.
        for (std::size_t i = 0; i < a.menisci.size(); ++i)
          for (std::size_t j = 0; j < b.menisci.size(); ++j)
            if (menisciCross(a.menisci[i], b.menisci[j])) fusedA[i] = fusedB[j] = 1, overlap = true;
        for (const WetStretch& wa : a.wet)
          for (const WetStretch& wb : b.wet)
            if (!overlap && wa.body == wb.body)
              overlap = stretchesOverlap(wa, wb, walks_[static_cast<std::size_t>(wa.body)],
                                         1e-10 * lengthScale_);
        if (overlap) join(parent, k, g);
      }
    }
  }
  d.clusters = groups(parent);
}

namespace {
// Angle per chord of the coarse bridge polygons used for air pockets [rad].
constexpr Real kCoarseArcStep = 0.2;
}  // namespace

const Ring& WaterModel::fineRing(const Distribution& d, int bridge) const {
  if (d.fineRings.empty()) d.fineRings.resize(d.bridges.size());
  Ring& ring = d.fineRings[static_cast<std::size_t>(bridge)];
  if (ring.empty())
    ring = d.bridges[static_cast<std::size_t>(bridge)].polygon(options_.arcAngleStep);
  return ring;
}

const Ring& WaterModel::coarseRing(const Distribution& d, int bridge) const {
  if (d.coarseRings.empty()) d.coarseRings.resize(d.bridges.size());
  Ring& ring = d.coarseRings[static_cast<std::size_t>(bridge)];
  if (ring.empty())
    ring = d.bridges[static_cast<std::size_t>(bridge)].polygon(
        std::max(kCoarseArcStep, options_.arcAngleStep));
  return ring;
}

bool WaterModel::insideDomain(const Ring& ring) const {
  if (!domainShape_) return true;
  const Real tol = -1e-12 * lengthScale_;
  return std::all_of(ring.begin(), ring.end(),
                     [&](const Vec2& p) { return domainShape_->containsStrictly(p, tol); });
}

std::vector<int> WaterModel::findIntruders(const Bridge& b) const {
  // Third bodies that reach into the bridge's region (penalty contacts let grains overlap).
  const int first = b.menisci.front().first, second = b.menisci.front().second;
  std::vector<int> out;
  for (int k : bodyGrid_->query(b.box)) {
    if (k == first || k == second) continue;
    const ConvexPolygon& shape = bodies_[static_cast<std::size_t>(k)].shape;
    bool meets = std::any_of(shape.vertices().begin(), shape.vertices().end(),
                             [&](const Vec2& v) { return b.contains(v); });
    for (std::size_t i = 0; !meets && i < b.chords.size(); ++i) {
      const Vec2& p = b.chords[i];
      const Vec2& q = b.chords[(i + 1) % b.chords.size()];
      for (std::size_t e = 0; !meets && e < shape.size(); ++e)
        meets = !intersectSegments(p, q, shape.vertex(e), shape.vertex(e + 1), -1e-9).empty();
    }
    if (meets) out.push_back(k);
  }
  return out;
}

IntPaths WaterModel::clusterWater(const Distribution& d, std::size_t cluster,
                                  bool inDomain) const {
  if (d.clusterUnions.empty()) d.clusterUnions.resize(d.clusters.size());
  std::optional<IntPaths>& water = d.clusterUnions[cluster];
  bool inside = true;
  for (int k : d.clusters[cluster])
    inside = inside && insideDomain(d.bridges[static_cast<std::size_t>(k)].chords);
  if (!water) {
    IntPaths rings, solids;
    for (int k : d.clusters[cluster]) {
      const Bridge& b = d.bridges[static_cast<std::size_t>(k)];
      rings.push_back(frame_->toPath(fineRing(d, k)));
      for (int body : b.intruders)
        solids.push_back(bodyPaths_[static_cast<std::size_t>(body)]);
    }
    water = solids.empty() ? unite(rings) : subtract(unite(rings), solids);
  }
  return inside || !inDomain ? *water : intersect(*water, domain_);
}

Real WaterModel::clusterArea(const Distribution& d, std::size_t cluster) const {
  const std::vector<int>& members = d.clusters[cluster];
  if (members.size() == 1) {
    const Bridge& b = d.bridges[static_cast<std::size_t>(members.front())];
    if (insideDomain(b.chords) && b.intruders.empty()) return b.area;
  }
  return frame_->area(clusterWater(d, cluster));
}

bool WaterModel::airDiskIsClear(int bridge, const Meniscus& m, const Distribution& d,
                                const AabbGrid& bridgeGrid, Real radius) const {
  // The air disk of radius r touching both bodies near the meniscus: its centre is the
  // meniscus centre for theta = 0, found by Newton's method on dist(o, F) = dist(o, S) = r.
  const ConvexPolygon& f = bodies_[static_cast<std::size_t>(m.first)].shape;
  const ConvexPolygon& s = bodies_[static_cast<std::size_t>(m.second)].shape;
  Vec2 o = m.centre;
  for (int it = 0; it < 8; ++it) {
    const Vec2 gf = o - f.closestBoundaryPoint(o), gs = o - s.closestBoundaryPoint(o);
    const Real df = gf.norm(), ds = gs.norm();
    if (std::abs(df - radius) <= 1e-9 * radius && std::abs(ds - radius) <= 1e-9 * radius) break;
    const Vec2 uf = gf / df, us = gs / ds;
    const Real det = cross(uf, us);
    if (!(std::abs(det) > 1e-9) || it == 7) return false;
    // Solve [uf; us] * step = [df - r; ds - r].
    const Vec2 step((us.y() * (df - radius) - uf.y() * (ds - radius)) / det,
                    (uf.x() * (ds - radius) - us.x() * (df - radius)) / det);
    o -= step;
  }
  const Real reach = radius * (1 - 1e-9);
  const Aabb box{o - Vec2(radius, radius), o + Vec2(radius, radius)};
  for (int b : bodyGrid_->query(box))
    if (bodies_[static_cast<std::size_t>(b)].shape.signedDistance(o) < reach) return false;
  return diskClearOfBridges(o, radius, d, bridgeGrid, bridge);
}

bool WaterModel::diskClearOfBridges(const Vec2& o, Real radius, const Distribution& d,
                                    const AabbGrid& bridgeGrid, int skip) const {
  const Real reach = radius * (1 - 1e-9);
  const Aabb box{o - Vec2(radius, radius), o + Vec2(radius, radius)};
  for (int k : bridgeGrid.query(box)) {
    if (k == skip) continue;
    const Ring& ring = coarseRing(d, k);
    if (insideRing(ring, o) || distanceToRing(ring, o) < reach) return false;
  }
  return true;
}

ClipperLib::IntPoint WaterModel::airProbe(const Meniscus& m) const {
  // The meniscus centre lies in the air unless theta > 90 deg puts it inside a body; then take
  // a point just inside the arc's middle.
  const std::vector<int> near = bodyGrid_->query({m.centre, m.centre});
  const bool inSolid = std::any_of(near.begin(), near.end(), [&](int b) {
    return bodies_[static_cast<std::size_t>(b)].shape.containsStrictly(m.centre, 0);
  });
  if (!inSolid) return frame_->toInt(m.centre);
  return frame_->toInt(m.centre + (1 - 1e-6) * m.radius * unitAt(m.startAngle - 0.5 * m.sweep));
}

IntPaths WaterModel::pocketAir(const Distribution& d, const Pocket& pocket,
                               const AabbGrid& bridgeGrid, bool fine, bool* holdsWater) const {
  const auto& cells = cells_->cells();
  IntPaths air;
  Aabb box = cells[static_cast<std::size_t>(pocket.cells.front())].box;
  for (int c : pocket.cells) {
    const PoreCell& cell = cells[static_cast<std::size_t>(c)];
    for (const auto& p : cell.region.paths()) air.push_back(p);
    box.include(cell.box);
  }
  for (int t : pocket.openThroats)
    for (const auto& p : cells_->throats()[static_cast<std::size_t>(t)].slit) air.push_back(p);
  IntPaths water;
  for (int k : bridgeGrid.query(box))
    water.push_back(frame_->toPath(fine ? fineRing(d, k) : coarseRing(d, k)));
  const IntPaths whole = unite(air);
  IntPaths left = water.empty() ? whole : subtract(whole, water);
  if (holdsWater)
    *holdsWater = !water.empty() && frame_->area(left) < (1 - 1e-9) * frame_->area(whole);
  // Throat cuts overshoot into the bodies: remove the solids again.
  if (!pocket.openThroats.empty()) {
    IntPaths solids;
    for (int b : bodyGrid_->query(box))
      solids.push_back(bodyPaths_[static_cast<std::size_t>(b)]);
    left = subtract(left, solids);
  }
  return left;
}

bool WaterModel::anyDiskFits(const IntPaths& air, Real radius) const {
  const double units = frame_->toUnits(radius) * (1 - 1e-6);
  // Water of no width (a bridge's ring running out and back along a face) cuts the air into
  // pieces that touch along a line: a closing by a few grid steps joins them again.
  for (const IntRegion& r : regions(closeGaps(air, 2)))
    if (diskFits(r, units)) return true;
  return false;
}

std::vector<WaterModel::Pocket> WaterModel::pockets(const Distribution& d) const {
  // Cells joined by throats that no bridge closes hold one air pocket.
  std::vector<long long> bridged;
  for (const auto& b : d.bridges) {
    const Meniscus& m = b.menisci.front();
    bridged.push_back(pairKey(m.first, m.second));
  }
  std::sort(bridged.begin(), bridged.end());
  const auto& throats = cells_->throats();
  std::vector<int> parent(cells_->cells().size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> open;
  for (int t = 0; t < static_cast<int>(throats.size()); ++t) {
    const Throat& th = throats[static_cast<std::size_t>(t)];
    const long long key = pairKey(th.first, th.second);
    if (th.cellA < 0 || th.cellB < 0 || std::binary_search(bridged.begin(), bridged.end(), key))
      continue;
    join(parent, th.cellA, th.cellB);
    open.push_back(t);
  }
  std::vector<Pocket> out;
  std::vector<int> slot(parent.size(), -1);
  for (const auto& group : groups(parent)) {
    for (int c : group) slot[static_cast<std::size_t>(c)] = static_cast<int>(out.size());
    out.push_back({group, {}});
  }
  for (int t : open)
    out[static_cast<std::size_t>(
            slot[static_cast<std::size_t>(throats[static_cast<std::size_t>(t)].cellA)])]
        .openThroats.push_back(t);
  return out;
}

void WaterModel::fillPores(Real radius, Distribution& d) const {
  const auto& cells = cells_->cells();
  d.filledCell.assign(cells.size(), 0);
  if (cells.empty()) return;
  std::vector<char> kept(cells.size(), 0);
  for (std::size_t c = 0; c < cells.size(); ++c) kept[c] = cells[c].open;
  std::vector<Aabb> bridgeBoxes;
  for (const auto& b : d.bridges) bridgeBoxes.push_back(b.box);
  const AabbGrid bridgeGrid(bridgeBoxes, suggestedCellSize(bridgeBoxes, 1e-9 * lengthScale_));
  // The cell on the air side of each surviving meniscus; a clear air disk keeps it.
  std::vector<std::vector<int>> airCell(d.bridges.size());
  for (std::size_t k = 0; k < d.bridges.size(); ++k)
    for (std::size_t i = 0; i < d.bridges[k].menisci.size(); ++i) {
      const Meniscus& m = d.bridges[k].menisci[i];
      const int c = d.fused[k][i] ? -1 : cells_->cellAt(airProbe(m));
      airCell[k].push_back(c);
      if (c >= 0 && !kept[static_cast<std::size_t>(c)] &&
          airDiskIsClear(static_cast<int>(k), m, d, bridgeGrid, radius))
        kept[static_cast<std::size_t>(c)] = 1;
    }

  for (const Pocket& pocket : pockets(d)) {
    const auto& members = pocket.cells;
    if (std::any_of(members.begin(), members.end(),
                    [&](int c) { return kept[static_cast<std::size_t>(c)]; }))
      continue;
    // Quick answer: a cell of the pocket whose deepest point holds an air disk clear of water.
    if (std::any_of(members.begin(), members.end(), [&](int c) {
          const PoreCell& cell = cells[static_cast<std::size_t>(c)];
          return cell.depth >= radius &&
                 diskClearOfBridges(cell.deepPoint, radius, d, bridgeGrid, -1);
        }))
      continue;
    // The exact test on the pocket's air, bridges polygonised coarsely. Water gets only into
    // a pocket that some bridge's water already reaches: one closed by non-wetting walls (a
    // grain in the corner of a dry box) stays air whatever its size.
    bool holdsWater = false;
    const IntPaths coarse = pocketAir(d, pocket, bridgeGrid, false, &holdsWater);
    if (!holdsWater || anyDiskFits(coarse, radius)) continue;
    // Filled: its water is the air left by the bridges as counted (fine polygons).
    const IntPaths water = pocketAir(d, pocket, bridgeGrid, true, nullptr);
    d.area += frame_->area(domainShape_ ? intersect(water, domain_) : water);
    for (int c : members) d.filledCell[static_cast<std::size_t>(c)] = 1;
    if (!water.empty()) joinBridgesNear(water, d);
    addFilled(water, d);
    // Menisci facing the filled pocket now lie inside water.
    for (std::size_t k = 0; k < d.bridges.size(); ++k)
      for (std::size_t i = 0; i < airCell[k].size(); ++i)
        if (std::find(members.begin(), members.end(), airCell[k][i]) != members.end())
          d.fused[k][i] = 1;
  }
}

void WaterModel::addFilled(const IntPaths& water, Distribution& d) const {
  for (IntRegion& r : regions(water))
    if (frame_->area(r.paths()) >= sliverArea_) d.filled.push_back(std::move(r));
}

WaterModel::Distribution WaterModel::distributeOnce(Real radius,
                                                    std::vector<Bridge> bridges) const {
  Distribution d;
  d.bridges = std::move(bridges);
  d.joined.assign(d.bridges.size(), 0);
  clusterOverlaps(d);
  for (std::size_t c = 0; c < d.clusters.size(); ++c) {
    const Real area = clusterArea(d, c);
    d.area += area;
    if (poreIsEnclosure_) d.openArea += area - enclosedPart(d, c, area, radius);
  }
  fillPores(radius, d);
  return d;
}

Real WaterModel::enclosedPart(const Distribution& d, std::size_t c, Real area,
                              Real radius) const {
  const std::vector<int>& cluster = d.clusters[c];
  const auto& cells = cells_->cells();
  const bool straddles = std::any_of(cluster.begin(), cluster.end(), [&](int k) {
    const Meniscus& m = d.bridges[static_cast<std::size_t>(k)].menisci.front();
    return std::binary_search(openingThroats_.begin(), openingThroats_.end(),
                              pairKey(m.first, m.second));
  });
  if (!straddles) {
    // All in one kind of cell: a point of the water just past the first meniscus tells which.
    const Meniscus& m = d.bridges[static_cast<std::size_t>(cluster.front())].menisci.front();
    const Vec2 inWater = m.centre + (1 + 1e-6) * radius * unitAt(m.startAngle - 0.5 * m.sweep);
    const int c = cells_->cellAt(frame_->toInt(inWater));
    return c >= 0 && !cells[static_cast<std::size_t>(c)].open ? area : 0;
  }
  // The cluster crosses a throat between the open outside and an enclosed cell: keep the part
  // inside the enclosed cells.
  Aabb box = d.bridges[static_cast<std::size_t>(cluster.front())].box;
  for (int k : cluster) {
    const Aabb& b = d.bridges[static_cast<std::size_t>(k)].box;
    box.include(b);
  }
  IntPaths enclosed;
  for (int c : cells_->cellsNear(box))
    if (!cells[static_cast<std::size_t>(c)].open)
      for (const auto& p : cells[static_cast<std::size_t>(c)].region.paths()) enclosed.push_back(p);
  return enclosed.empty() ? 0 : frame_->area(intersect(clusterWater(d, c), enclosed));
}

WaterModel::Distribution WaterModel::distribute(Real radius) const {
  std::vector<Bridge> bridges = findBridges(radius);
  // A half closed across a gap holds only with water on both sides of its neck: drop those
  // whose pore across stays air, and settle the pores again without them.
  for (;;) {
    Distribution d = distributeOnce(radius, std::move(bridges));
    std::vector<char> stands(d.bridges.size(), 1);
    for (std::size_t k = 0; k < d.bridges.size(); ++k)
      if (d.bridges[k].acrossGap) {
        const int c = cells_->cellAt(frame_->toInt(d.bridges[k].acrossNeck));
        stands[k] = c >= 0 && d.filledCell[static_cast<std::size_t>(c)];
      }
    if (std::all_of(stands.begin(), stands.end(), [](char s) { return s; })) {
      closeFreeBoundary(radius, d);
      return d;
    }
    bridges.clear();
    for (std::size_t k = 0; k < d.bridges.size(); ++k)
      if (stands[k]) bridges.push_back(std::move(d.bridges[k]));
  }
}

Real WaterModel::waterArea(Real radius) const { return distribute(radius).area; }

CapillaryResult WaterModel::evaluate(Real radius) const {
  const Distribution d = distribute(radius);
  CapillaryResult out;
  out.radius = radius;
  out.suction = options_.surfaceTension / radius;
  out.waterArea = d.area;
  out.poreArea = poreArea_;
  if (poreArea_) out.saturation = (out.waterArea - d.openArea) / *poreArea_;
  auto addRegions = [&](const IntPaths& paths) {
    for (const IntRegion& r : regions(paths)) {
      if (frame_->area(r.paths()) < sliverArea_) continue;
      WaterPolygon w{frame_->toRing(r.outer), {}};
      for (const auto& hole : r.holes) w.holes.push_back(frame_->toRing(hole));
      out.water.push_back(std::move(w));
    }
  };
  for (std::size_t c = 0; c < d.clusters.size(); ++c) {
    const std::vector<int>& cluster = d.clusters[c];
    const Bridge& b = d.bridges[static_cast<std::size_t>(cluster.front())];
    if (cluster.size() == 1 && insideDomain(b.chords) && b.intruders.empty())
      out.water.push_back({fineRing(d, cluster.front()), {}});
    else
      addRegions(clusterWater(d, c));
  }
  for (const auto& pocket : d.filled)
    addRegions(domainShape_ ? intersect(pocket.paths(), domain_) : pocket.paths());
  addForces(d, radius, out);
  return out;
}

void WaterModel::addForces(const Distribution& d, Real radius, CapillaryResult& out) const {
  const Real tolerance = 1e-10 * lengthScale_;
  // Stage 6 leaves the boundary it walked last; walk it here only where stage 6 had nothing to do.
  WaterBoundary walked;
  if (!d.boundary)
    walked = splitWaterBoundary(finalWater(d).regions, *frame_, bodies_, *bodyGrid_, tolerance);
  const WaterBoundary& boundary = d.boundary ? *d.boundary : walked;
  const auto unbalanced =
      addWaterForces(boundary, allMenisci(d), bodies_, radius, options_.surfaceTension,
                     options_.contactTolerance, tolerance, out);
  // Newton's third law, measured: net force and torque about the middle of the bodies.
  ForceBalance& balance = out.balance;
  const Vec2 middle = 0.5 * (extent_.lo + extent_.hi);
  Real largest = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyCapillaryResult& r = out.bodies[b];
    balance.netForce += r.force;
    balance.netTorque += r.torque + cross(bodies_[b].shape.centroid() - middle, r.force);
    largest = std::max(largest, r.force.norm());
  }
  balance.closedChains = static_cast<int>(unbalanced.size());
  if (largest > 0) {
    balance.relativeForce = balance.netForce.norm() / largest;
    balance.relativeTorque = std::abs(balance.netTorque) / (largest * typicalSize_);
    for (const auto& u : unbalanced)
      balance.closureForce = std::max(balance.closureForce, u.change / largest);
  }
}

}  // namespace capnmm
