// SPDX-License-Identifier: MIT
#include "capillary/meniscus_search.hpp"

#include <limits>

namespace capnmm {

namespace {
// Angular margin at the arc ends: crossings closer than this are the contact itself [rad].
constexpr Real kEndMargin = 1e-6;
// Angular offset used to confirm that a crossing really enters the body [rad].
constexpr Real kProbe = 1e-5;
}  // namespace

MeniscusSearch::MeniscusSearch(const std::vector<CapillaryBody>& bodies,
                               const std::vector<BoundaryWalk>& walks, const AabbGrid& bodyGrid,
                               Real lengthScale)
    : bodies_(bodies), walks_(walks), grid_(bodyGrid), lengthScale_(lengthScale) {}

Real MeniscusSearch::contactParameter(int body, const CtPiece& piece, const Vec2& point) const {
  const BoundaryWalk& walk = walks_[static_cast<std::size_t>(body)];
  return piece.isArc ? walk.atVertex(static_cast<std::size_t>(piece.index))
                     : walk.atEdgePoint(static_cast<std::size_t>(piece.index), point);
}

bool MeniscusSearch::arcIsClear(const Vec2& centre, Real radius, Real start, Real sweep, int first,
                                const Vec2& pointFirst, int second, const Vec2& pointSecond) const {
  const Real tol = 1e-12 * lengthScale_;
  const Aabb box{centre - Vec2(radius, radius), centre + Vec2(radius, radius)};
  const Vec2 middle = centre + radius * unitAt(start - 0.5 * sweep);
  for (int b : grid_.query(box)) {
    const ConvexPolygon& shape = bodies_[static_cast<std::size_t>(b)].shape;
    if (b != first && shape.containsStrictly(pointFirst, tol)) return false;
    if (b != second && shape.containsStrictly(pointSecond, tol)) return false;
    if (shape.containsStrictly(middle, tol)) return false;
    for (std::size_t e = 0; e < shape.size(); ++e) {
      const Vec2 a = shape.vertex(e), d = shape.vertex(e + 1) - a;
      for (Real t : segmentCircleParameters(a, a + d, centre, radius)) {
        if (t < 0 || t > 1) continue;
        const Vec2 x = a + t * d - centre;
        const Real u = wrapTwoPi(start - std::atan2(x.y(), x.x()));
        if (u <= kEndMargin || u >= sweep - kEndMargin) continue;
        for (Real probe : {u - kProbe, u + kProbe})
          if (probe > 0 && probe < sweep &&
              shape.containsStrictly(centre + radius * unitAt(start - probe), tol))
            return false;
      }
    }
  }
  return true;
}

Meniscus MeniscusSearch::meniscusAt(int first, int second, Real radius,
                                    const std::vector<CtPiece>& firstClockwise,
                                    const std::vector<CtPiece>& secondAnticlockwise,
                                    const CtCrossing& c) const {
  const Real sF =
      contactParameter(first, firstClockwise[static_cast<std::size_t>(c.pieceFirst)], c.pointFirst);
  const Real sS = contactParameter(
      second, secondAnticlockwise[static_cast<std::size_t>(c.pieceSecond)], c.pointSecond);
  return makeMeniscus(first, sF, c.pointFirst, second, sS, c.pointSecond, c.centre, radius);
}

std::optional<Meniscus> MeniscusSearch::find(int first, int second, Real radius,
                                             const std::vector<CtPiece>& firstClockwise,
                                             const std::vector<CtPiece>& secondAnticlockwise,
                                             const PairNeck& neck) const {
  std::optional<Meniscus> best;
  Real bestDistance = std::numeric_limits<Real>::infinity();
  const Real lengthTol = 1e-10 * lengthScale_;
  const BoundaryWalk& fw = walks_[static_cast<std::size_t>(first)];
  const BoundaryWalk& sw = walks_[static_cast<std::size_t>(second)];
  for (const CtCrossing& c : crossings(firstClockwise, secondAnticlockwise, lengthTol)) {
    const Vec2 dF = c.pointFirst - c.centre, dS = c.pointSecond - c.centre;
    const Real start = std::atan2(dF.y(), dF.x());
    const Real sweep = wrapTwoPi(start - std::atan2(dS.y(), dS.x()));
    // Concave menisci only: the arc from F to S turns clockwise about a centre on the air side
    // by less than a half turn; the rest are the convex solutions of the CT crossing.
    if (sweep <= 1e-9 || sweep > kPi * (1 + 1e-9)) continue;
    if (!arcIsClear(c.centre, radius, start, sweep, first, c.pointFirst, second, c.pointSecond))
      continue;
    Meniscus m = meniscusAt(first, second, radius, firstClockwise, secondAnticlockwise, c);
    const Real distance = distanceToNeck(m, fw, sw, neck);
    if (!best || distance < bestDistance) {
      bestDistance = distance;
      best = std::move(m);
    }
  }
  return best;
}

}  // namespace capnmm
