// SPDX-License-Identifier: MIT
#include "capillary/pore_cells.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

#include "geometry/circle_geometry.hpp"

namespace capnmm {

ClipperLib::Path slitAcross(const Vec2& a, const Vec2& b, const Vec2& fallback,
                            const IntegerFrame& frame) {
  const Real unit = 1 / frame.toUnits(1);
  const Vec2 along = (b - a).norm() > kThroatSlitHalfWidth * unit ? Vec2(b - a) : fallback;
  const Vec2 d = along.normalized(), w = perpLeft(d) * (kThroatSlitHalfWidth * unit);
  const Vec2 over = d * (kThroatSlitHalfWidth * unit);
  return frame.toPath({a - over - w, b + over - w, b + over + w, a - over + w});
}

namespace {

// Distance from p to the nearest edge of the rings.
Real distanceToRings(const std::vector<Ring>& rings, const Vec2& p) {
  Real best = std::numeric_limits<Real>::infinity();
  for (const Ring& ring : rings) best = std::min(best, distanceToRing(ring, p));
  return best;
}

// A point deep inside the region (coarse grid search, then local refinement) and its depth.
std::pair<Vec2, Real> deepestPoint(const IntRegion& region, const IntegerFrame& frame,
                                   const Aabb& box) {
  std::vector<Ring> rings;
  for (const auto& p : region.paths()) rings.push_back(frame.toRing(p));
  Vec2 best = 0.5 * (box.lo + box.hi);
  Real depth = 0;
  Vec2 step = (box.hi - box.lo) / 8;
  Vec2 lo = box.lo;
  for (int level = 0; level < 4; ++level) {
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        const Vec2 p = lo + Vec2(i * step.x(), j * step.y());
        if (!region.contains(frame.toInt(p))) continue;
        const Real d = distanceToRings(rings, p);
        if (d > depth) depth = d, best = p;
      }
    lo = best - step;
    step /= 4;
  }
  return {best, depth};
}

bool segmentHitsBody(const Vec2& a, const Vec2& b, const ConvexPolygon& shape) {
  const Vec2 mid = 0.5 * (a + b);
  const Real tol = 1e-9 * (b - a).norm();
  if (shape.containsStrictly(mid, tol)) return true;
  for (std::size_t e = 0; e < shape.size(); ++e)
    if (!intersectSegments(a, b, shape.vertex(e), shape.vertex(e + 1), -1e-9).empty()) return true;
  return false;
}
}  // namespace

PoreCells::PoreCells(const std::vector<CapillaryBody>& bodies, const std::vector<PairNeck>& gaps,
                     const std::vector<std::pair<int, int>>& gapPairs, const IntPaths& voidPaths,
                     const IntegerFrame& frame, const Aabb& extent)
    : frame_(frame) {
  std::vector<Aabb> bodyBoxes;
  for (const auto& b : bodies) bodyBoxes.push_back(b.shape.aabb());
  const AabbGrid bodyGrid(bodyBoxes, suggestedCellSize(bodyBoxes, 0));

  // Accept throats from the narrowest up; a throat through a third body or across an accepted
  // throat is not a throat.
  std::vector<std::size_t> order(gaps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return gaps[a].gap < gaps[b].gap; });
  std::vector<Aabb> throatBoxes;
  for (const PairNeck& g : gaps) {
    const NeckPoint& n = g.points.front();
    throatBoxes.push_back({n.onFirst.cwiseMin(n.onSecond), n.onFirst.cwiseMax(n.onSecond)});
  }
  const AabbGrid throatGrid(throatBoxes, suggestedCellSize(bodyBoxes, 0));
  std::vector<char> isAccepted(gaps.size(), 0);
  std::vector<std::pair<Vec2, Vec2>> accepted;
  IntPaths slits;
  const Real unit = 1 / frame.toUnits(1);
  for (std::size_t k : order) {
    const NeckPoint& n = gaps[k].points.front();
    const Vec2 a = n.onFirst, b = n.onSecond;
    const auto [i, j] = gapPairs[k];
    const Aabb& box = throatBoxes[k];
    bool blocked = false;
    for (int c : bodyGrid.query(box))
      if (c != i && c != j && segmentHitsBody(a, b, bodies[static_cast<std::size_t>(c)].shape))
        blocked = true;
    for (int other : throatGrid.query(box)) {
      if (blocked) break;
      if (!isAccepted[static_cast<std::size_t>(other)]) continue;
      const NeckPoint& m = gaps[static_cast<std::size_t>(other)].points.front();
      blocked = !intersectSegments(a, b, m.onFirst, m.onSecond, -1e-9).empty();
    }
    if (blocked) continue;
    isAccepted[k] = 1;
    accepted.emplace_back(a, b);
    // Touching bodies give a throat of zero length: cut it along the line of centroids.
    Throat t;
    t.first = i;
    t.second = j;
    t.slit = {slitAcross(a, b,
                         bodies[static_cast<std::size_t>(j)].shape.centroid() -
                             bodies[static_cast<std::size_t>(i)].shape.centroid(),
                         frame)};
    throats_.push_back(std::move(t));
    slits.push_back(throats_.back().slit.front());
  }

  const ClipperLib::IntPoint lo = frame.toInt(extent.lo), hi = frame.toInt(extent.hi);
  // Slivers of void that round-off leaves along contacts and slits are no pores.
  const Real sliver = 1e-12 * (extent.hi - extent.lo).squaredNorm();
  for (IntRegion& r : regions(slits.empty() ? voidPaths : subtract(voidPaths, slits))) {
    const Real area = frame.area(r.paths());
    if (area < sliver) continue;
    PoreCell cell;
    cell.box = {frame.toReal(r.outer[0]), frame.toReal(r.outer[0])};
    for (const auto& p : r.outer) {
      const Vec2 q = frame.toReal(p);
      cell.box.include(q);
      if ((p.X <= lo.X || p.Y <= lo.Y || p.X >= hi.X || p.Y >= hi.Y)) cell.open = true;
    }
    cell.area = area;
    std::tie(cell.deepPoint, cell.depth) = deepestPoint(r, frame, cell.box);
    cell.region = std::move(r);
    cells_.push_back(std::move(cell));
  }
  std::vector<Aabb> cellBoxes;
  for (const auto& c : cells_) cellBoxes.push_back(c.box);
  grid_ = std::make_unique<AabbGrid>(cellBoxes, suggestedCellSize(cellBoxes, 0));

  for (std::size_t t = 0; t < throats_.size(); ++t) {
    const auto& [a, b] = accepted[t];
    const auto& slit = throats_[t].slit.front();
    const Vec2 across = frame.toReal(slit[3]) - frame.toReal(slit[0]);
    const Vec2 mid = 0.5 * (a + b), side = across.normalized() * (4 * kThroatSlitHalfWidth * unit);
    throats_[t].cellA = cellAt(frame.toInt(mid + side));
    throats_[t].cellB = cellAt(frame.toInt(mid - side));
  }
}

std::vector<int> PoreCells::cellsNear(const Aabb& box) const {
  return cells_.empty() ? std::vector<int>{} : grid_->query(box);
}

int PoreCells::cellAt(const ClipperLib::IntPoint& p) const {
  if (cells_.empty()) return -1;
  const Vec2 q = frame_.toReal(p);
  for (int c : grid_->query({q, q}))
    if (cells_[static_cast<std::size_t>(c)].region.contains(p)) return c;
  return -1;
}

}  // namespace capnmm
