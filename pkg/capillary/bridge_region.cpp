// SPDX-License-Identifier: MIT
#include "capillary/bridge_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "geometry/circle_geometry.hpp"

namespace capnmm {

namespace {

// Largest angle between the arc samples used to detect fused menisci [rad].
constexpr Real kSampleStep = 0.1;

// Whether segment ab's box, grown by pad, meets box.
bool segmentMeetsBox(const Vec2& a, const Vec2& b, const Aabb& box, Real pad) {
  return Aabb::ofSegment(a, b).inflated(pad).overlaps(box);
}

// A length [m] above the round-off of any distance or crossing computed from p's and q's
// coordinates (1e4 ulps of their magnitude): what the exact pruning below allows for.
Real roundOffPad(const ConvexPolygon& p, const ConvexPolygon& q) {
  const Real m = std::max({p.aabb().lo.cwiseAbs().maxCoeff(), p.aabb().hi.cwiseAbs().maxCoeff(),
                           q.aabb().lo.cwiseAbs().maxCoeff(), q.aabb().hi.cwiseAbs().maxCoeff()});
  return 1e-12 * m;
}

// The point of segment ab closest to v.
Vec2 closestOnSegment(const Vec2& v, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  return a + std::clamp((v - a).dot(e) / e.squaredNorm(), Real(0), Real(1)) * e;
}

// The squared distance [m^2] of the closest vertex-edge pair of p's vertices against q's edges,
// if below `best`: vertices are visited nearest q's box first, and a vertex or edge is skipped
// when its box distance exceeds the best distance so far by more than `pad`.
Real closestVertexEdgeDistance(const ConvexPolygon& p, const ConvexPolygon& q, Real pad,
                               Real best) {
  const std::size_t n = p.size(), m = q.size();
  std::vector<std::pair<Real, std::size_t>> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = {q.aabb().squaredDistance(p.vertex(i)), i};
  std::sort(order.begin(), order.end());
  auto bound = [&] {
    const Real reach = std::sqrt(best) + pad;
    return reach * reach;
  };
  Real limit = bound();
  for (const auto& [boxDistance, i] : order) {
    if (boxDistance > limit) break;
    const Vec2& v = p.vertex(i);
    for (std::size_t j = 0; j < m; ++j) {
      const Vec2& a = q.vertex(j);
      const Vec2& b = q.vertex(j + 1);
      if (Aabb::ofSegment(a, b).squaredDistance(v) > limit) continue;
      const Real d = (v - closestOnSegment(v, a, b)).squaredNorm();
      if (d < best) best = d, limit = bound();
    }
  }
  return best;
}

// The first vertex-edge pair, in index order (vertex, then edge), of p's vertices against q's
// edges closer than sqrt(limit): the neck point, with its squared distance [m^2].
std::optional<std::pair<NeckPoint, Real>> firstVertexEdgeWithin(
    const ConvexPolygon& p, const BoundaryWalk& pw, const ConvexPolygon& q,
    const BoundaryWalk& qw, bool pIsFirst, Real limit) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& v = p.vertex(i);
    if (q.aabb().squaredDistance(v) > limit) continue;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const Vec2& a = q.vertex(j);
      const Vec2& b = q.vertex(j + 1);
      if (Aabb::ofSegment(a, b).squaredDistance(v) > limit) continue;
      const Vec2 c = closestOnSegment(v, a, b);
      const Real d = (v - c).squaredNorm();
      if (d > limit) continue;
      const Real sv = pw.atVertex(i), sc = qw.atEdgePoint(j, c);
      return std::make_pair(pIsFirst ? NeckPoint{v, c, sv, sc} : NeckPoint{c, v, sc, sv}, d);
    }
  }
  return std::nullopt;
}

// A crossing of p's boundary with q's: the point, p's boundary parameter there, and whether
// p's boundary enters q there walking anticlockwise.
struct Crossing {
  Vec2 point;
  Real s;
  bool entering;
};

// The crossings of p's boundary with q's boundary pushed out by `band` (each edge moved along
// its outward normal, consecutive ones joined at their mitre).
std::vector<Crossing> bandCrossings(const ConvexPolygon& p, const BoundaryWalk& pw,
                                    const ConvexPolygon& q, Real band) {
  std::vector<Vec2> pushed(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Vec2 a = q.normal((k + q.size() - 1) % q.size()), b = q.normal(k);
    pushed[k] = q.vertex(k) + band * (a + b) / (1 + a.dot(b));
  }
  Aabb pushedBox{pushed[0], pushed[0]};
  for (const Vec2& v : pushed) pushedBox.include(v);
  const Real pad = roundOffPad(p, q) + band;
  std::vector<Crossing> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!segmentMeetsBox(p.vertex(i), p.vertex(i + 1), pushedBox, pad)) continue;
    for (std::size_t k = 0; k < pushed.size(); ++k) {
      const Vec2& c = pushed[k];
      const Vec2& d = pushed[(k + 1) % pushed.size()];
      if (!segmentMeetsBox(p.vertex(i), p.vertex(i + 1), Aabb::ofSegment(c, d), pad)) continue;
      for (const Vec2& x : intersectSegments(p.vertex(i), p.vertex(i + 1), c, d, 0.0))
        out.push_back(
            {x, pw.atEdgePoint(i, x), (p.vertex(i + 1) - p.vertex(i)).dot(q.normal(k)) < 0});
    }
  }
  return out;
}

// Two bodies within `band` of each other: the two ends of the touching stretch, each a point on
// both boundaries (the crossing on one paired with the nearest crossing on the other); empty
// unless each boundary crosses the other's band exactly twice.
std::vector<NeckPoint> bandNeck(const ConvexPolygon& first, const BoundaryWalk& firstWalk,
                                const ConvexPolygon& second, const BoundaryWalk& secondWalk,
                                Real band) {
  const auto onFirst = bandCrossings(first, firstWalk, second, band);
  const auto onSecond = bandCrossings(second, secondWalk, first, band);
  if (onFirst.size() != 2 || onSecond.size() != 2) return {};
  std::vector<NeckPoint> out;
  for (const Crossing& x : onFirst) {
    const Crossing& y =
        (onSecond[0].point - x.point).squaredNorm() <= (onSecond[1].point - x.point).squaredNorm()
            ? onSecond[0]
            : onSecond[1];
    out.push_back({x.point, y.point, x.s, y.s, x.entering});
  }
  if ((out[0].onSecond - out[1].onSecond).squaredNorm() == 0) return {};
  return out;
}

}  // namespace

PairNeck computeNeck(const ConvexPolygon& first, const BoundaryWalk& firstWalk,
                     const ConvexPolygon& second, const BoundaryWalk& secondWalk,
                     Real contactTolerance) {
  // Within the tolerance the bodies touch wherever their boundaries are closer than it (slightly
  // apart, or overlapping at one end of a face and a hair apart at the other).
  if (contactTolerance > 0 && first.aabb().inflated(contactTolerance).overlaps(second.aabb())) {
    auto ends = bandNeck(first, firstWalk, second, secondWalk, contactTolerance);
    if (!ends.empty()) return PairNeck{true, std::move(ends), 0};
  }
  PairNeck neck;
  const Real tol = 1e-12 * (first.aabb().hi - first.aabb().lo).norm();
  const Real pad = roundOffPad(first, second);
  // A crossing lies in both edges' boxes: edges whose boxes (grown by the round-off) miss the
  // other body's box or the other edge's box are skipped, in the same order as all pairs.
  const bool boxesMeet = first.aabb().inflated(pad).overlaps(second.aabb());
  for (std::size_t i = 0; boxesMeet && i < first.size(); ++i) {
    if (!segmentMeetsBox(first.vertex(i), first.vertex(i + 1), second.aabb(), pad)) continue;
    for (std::size_t j = 0; j < second.size(); ++j) {
      if (!segmentMeetsBox(first.vertex(i), first.vertex(i + 1),
                           Aabb::ofSegment(second.vertex(j), second.vertex(j + 1)), pad))
        continue;
      const auto hits = intersectSegments(first.vertex(i), first.vertex(i + 1), second.vertex(j),
                                          second.vertex(j + 1), 0.0);
      for (const Vec2& x : hits) {
        const bool seen =
            std::any_of(neck.points.begin(), neck.points.end(),
                        [&](const NeckPoint& p) { return (p.onFirst - x).norm() <= tol; });
        const bool entering = (first.vertex(i + 1) - first.vertex(i)).dot(second.normal(j)) < 0;
        if (!seen)
          neck.points.push_back(
              {x, x, firstWalk.atEdgePoint(i, x), secondWalk.atEdgePoint(j, x), entering});
      }
    }
  }
  if (neck.points.size() >= 2) {
    neck.overlapping = true;
    return neck;
  }
  neck.points.clear();
  // The closest vertex-edge pair. Parallel faces are closest all along their common stretch:
  // of the pairs within 1e-9 of the bodies' size (and round-off) of the least distance, the
  // first in index order (first's vertices, then second's) is the neck, so that neither
  // round-off nor the last digits of the input move it along the gap.
  Real best = std::numeric_limits<Real>::infinity();
  best = closestVertexEdgeDistance(first, second, pad, best);
  best = closestVertexEdgeDistance(second, first, pad, best);
  const Real size = std::max((first.aabb().hi - first.aabb().lo).norm(),
                             (second.aabb().hi - second.aabb().lo).norm());
  const Real reach = std::sqrt(best) + pad + 1e-9 * size;
  auto pick = firstVertexEdgeWithin(first, firstWalk, second, secondWalk, true, reach * reach);
  if (!pick) pick = firstVertexEdgeWithin(second, secondWalk, first, firstWalk, false, reach * reach);
  neck.points.push_back(pick->first);
  neck.gap = std::sqrt(pick->second);
  return neck;
}

Meniscus makeMeniscus(int first, Real sFirst, const Vec2& pointFirst, int second, Real sSecond,
                      const Vec2& pointSecond, const Vec2& centre, Real radius) {
  Meniscus m;
  m.first = first;
  m.second = second;
  m.centre = centre;
  m.radius = radius;
  m.pointFirst = pointFirst;
  m.pointSecond = pointSecond;
  m.sFirst = sFirst;
  m.sSecond = sSecond;
  const Vec2 dF = pointFirst - centre, dS = pointSecond - centre;
  m.startAngle = std::atan2(dF.y(), dF.x());
  m.sweep = wrapTwoPi(m.startAngle - std::atan2(dS.y(), dS.x()));
  const int samples = std::max(4, static_cast<int>(std::ceil(m.sweep / kSampleStep)));
  const Real step = -m.sweep / samples, c = std::cos(step), s = std::sin(step);
  Vec2 u = dF / radius;
  for (int k = 1; k < samples; ++k) {
    u = Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
    m.arcSamples.push_back(centre + radius * u);
  }
  return m;
}

bool menisciCross(const Meniscus& a, const Meniscus& b) {
  // As anticlockwise arcs: from the second contact back to the first.
  const Arc arcA{a.centre, a.radius, a.startAngle - a.sweep, a.sweep};
  const Arc arcB{b.centre, b.radius, b.startAngle - b.sweep, b.sweep};
  const Real tol = 1e-9 * std::max(a.radius, b.radius);
  for (const Vec2& x : intersectArcs(arcA, arcB, 0)) {
    const bool atEnd = (x - a.pointFirst).norm() < tol || (x - a.pointSecond).norm() < tol ||
                       (x - b.pointFirst).norm() < tol || (x - b.pointSecond).norm() < tol;
    if (!atEnd) return true;
  }
  return false;
}

namespace {

void appendChord(Bridge& b, const Meniscus& m) {
  b.arcStarts.push_back(b.chords.size());
  b.chords.push_back(m.pointFirst);
  b.chords.push_back(m.pointSecond);
}

void appendClockwise(Ring& ring, const BoundaryWalk& walk, Real from, Real to) {
  for (std::size_t v : walk.verticesClockwise(from, to)) ring.push_back(walk.vertex(v));
}

Real segmentArea(const Meniscus& m) {
  return 0.5 * m.radius * m.radius * (m.sweep - std::sin(m.sweep));
}

// Area and box; false if the region is empty or wound the wrong way.
bool finish(Bridge& b) {
  b.area = signedArea(b.chords);
  for (const Meniscus& m : b.menisci) b.area -= segmentArea(m);
  if (!(b.area > 0)) return false;
  b.box = {b.chords[0], b.chords[0]};
  for (const Vec2& p : b.chords) b.box.include(p);
  // An arc may bulge out of the chord polygon (across the neck of a half closed across a gap):
  // the box takes its extreme points too, so that every pore its polygon reaches finds it.
  for (const Meniscus& m : b.menisci)
    for (int k = 0; k < 4; ++k) {
      const Real angle = 0.5 * kPi * k;
      if (wrapTwoPi(m.startAngle - angle) < m.sweep)
        b.box.include(m.centre + m.radius * unitAt(angle));
    }
  return true;
}

// The neck point reached first walking anticlockwise along F from F's contact; walking
// clockwise along S from S's contact must reach the same one, and the contact must open there
// (else the meniscus sits at the far end of the contact, as in the corner where two touching
// faces end together, and the walk to the neck would run along the contact). Returns its index
// and distances.
std::optional<std::size_t> nearestNeckPoint(const Meniscus& m, const BoundaryWalk& fw,
                                            const BoundaryWalk& sw, const PairNeck& neck, Real& dF,
                                            Real& dS) {
  std::size_t pickF = 0, pickS = 0;
  dF = dS = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0; k < neck.points.size(); ++k) {
    const Real f = fw.ccwDistance(m.sFirst, neck.points[k].sFirst);
    const Real s = sw.ccwDistance(neck.points[k].sSecond, m.sSecond);
    if (f < dF) dF = f, pickF = k;
    if (s < dS) dS = s, pickS = k;
  }
  if (pickF != pickS || !neck.points[pickF].opensOnFirst) return std::nullopt;
  return pickF;
}

}  // namespace

Real distanceToNeck(const Meniscus& m, const BoundaryWalk& firstWalk,
                    const BoundaryWalk& secondWalk, const PairNeck& neck) {
  Real dF, dS;
  if (!nearestNeckPoint(m, firstWalk, secondWalk, neck, dF, dS))
    return std::numeric_limits<Real>::infinity();
  return dF + dS;
}

bool Bridge::contains(const Vec2& p) const {
  if (p.x() < box.lo.x() || p.x() > box.hi.x() || p.y() < box.lo.y() || p.y() > box.hi.y())
    return false;
  // Inside the chord polygon and outside every meniscus's air disk (the segment it cuts off).
  return insideRing(chords, p) &&
         std::all_of(menisci.begin(), menisci.end(), [&](const Meniscus& m) {
           return (p - m.centre).squaredNorm() >= m.radius * m.radius;
         });
}

Ring Bridge::polygon(Real arcStep) const {
  Ring ring;
  ring.reserve(chords.size() + 64);
  for (std::size_t i = 0; i < chords.size(); ++i) {
    ring.push_back(chords[i]);
    for (std::size_t k = 0; k < menisci.size(); ++k)
      if (arcStarts[k] == i) {
        const Meniscus& m = menisci[k];
        const auto arc =
            areaPreservingArcInterior(m.centre, m.radius, m.startAngle, m.sweep, arcStep);
        ring.insert(ring.end(), arc.begin(), arc.end());
      }
  }
  return ring;
}

std::optional<Bridge> halfBridge(const Meniscus& m, const BoundaryWalk& firstWalk,
                                 const BoundaryWalk& secondWalk, const PairNeck& neck,
                                 bool acrossGap) {
  Real dF, dS;
  const auto pick = nearestNeckPoint(m, firstWalk, secondWalk, neck, dF, dS);
  if (!pick || dF > 0.5 * firstWalk.perimeter() || dS > 0.5 * secondWalk.perimeter())
    return std::nullopt;
  const NeckPoint& n = neck.points[*pick];
  Bridge b;
  b.menisci.push_back(m);
  b.wet = {{m.first, m.sFirst, dF}, {m.second, n.sSecond, dS}};
  appendChord(b, m);
  appendClockwise(b.chords, secondWalk, m.sSecond, n.sSecond);
  b.chords.push_back(n.onSecond);
  if ((n.onFirst - n.onSecond).squaredNorm() > 0) b.chords.push_back(n.onFirst);
  if (acrossGap) {
    // The water lies left of the neck run from S to F; the point across lies right of it.
    const Vec2 across = n.onFirst - n.onSecond;
    b.acrossGap = true;
    b.acrossNeck = 0.5 * (n.onFirst + n.onSecond) + 1e-6 * perpRight(across);
  }
  appendClockwise(b.chords, firstWalk, n.sFirst, m.sFirst);
  if (!finish(b)) return std::nullopt;
  return b;
}

std::optional<Bridge> fullBridge(const Meniscus& m, const Meniscus& twin, const BoundaryWalk& walkA,
                                 const BoundaryWalk& walkB) {
  // A is wet anticlockwise from m's first contact to twin's second; B from twin's first to m's
  // second.
  const Real wetA = walkA.ccwDistance(m.sFirst, twin.sSecond);
  const Real wetB = walkB.ccwDistance(twin.sFirst, m.sSecond);
  if (wetA > 0.5 * walkA.perimeter() || wetB > 0.5 * walkB.perimeter()) return std::nullopt;
  // Below the radius where a bridge can span the gap the two menisci cross in the neck.
  if (menisciCross(m, twin)) return std::nullopt;
  Bridge b;
  b.menisci = {m, twin};
  b.wet = {{m.first, m.sFirst, wetA}, {twin.first, twin.sFirst, wetB}};
  appendChord(b, m);
  appendClockwise(b.chords, walkB, m.sSecond, twin.sFirst);
  appendChord(b, twin);
  appendClockwise(b.chords, walkA, twin.sSecond, m.sFirst);
  if (!finish(b)) return std::nullopt;
  return b;
}

}  // namespace capnmm
