// SPDX-License-Identifier: MIT
#include "capillary/water_forces.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace capnmm {

namespace {

bool followsCircle(const FreeChain& chain, const Vec2& centre, Real radius) {
  // The polygonised arc keeps its vertices within a hair of the circle.
  return std::all_of(chain.points.begin(), chain.points.end(), [&](const Vec2& p) {
    return std::abs((p - centre).norm() - radius) <= 1e-3 * radius;
  });
}

// The meniscus whose arc the chain follows from its first contact to its second: one the
// distribution built, else the arc of radius r through the chain's ends that it follows
// clockwise (an interface that the last stage shaped, doc/theory.md §5).
std::optional<Meniscus> matchingMeniscus(const FreeChain& chain,
                                         const std::vector<std::vector<const Meniscus*>>& byFirst,
                                         Real radius, Real tolerance) {
  const Vec2& a = chain.points.front();
  const Vec2& b = chain.points.back();
  for (const Meniscus* m : byFirst[static_cast<std::size_t>(chain.startBody)])
    if (m->second == chain.endBody && (m->pointFirst - a).norm() <= tolerance &&
        (m->pointSecond - b).norm() <= tolerance && followsCircle(chain, m->centre, m->radius))
      return *m;
  const Vec2 chord = b - a;
  const Real half = 0.5 * chord.norm();
  if (chain.points.size() < 3 || !(half > 0) || half > radius) return std::nullopt;
  const Vec2 mid = 0.5 * (a + b);
  const Vec2 offset = perpRight(chord).normalized() * std::sqrt(radius * radius - half * half);
  for (const Vec2& centre : {Vec2(mid + offset), Vec2(mid - offset)}) {
    if (!followsCircle(chain, centre, radius)) continue;
    // Clockwise about the centre from a to b: the chain's second point turns that way.
    if (cross(chain.points[1] - centre, a - centre) <= 0) continue;
    return makeMeniscus(chain.startBody, 0, a, chain.endBody, 0, b, centre, radius);
  }
  return std::nullopt;
}

Vec2 startTangent(const FreeChain& c) { return (c.points[1] - c.points[0]).normalized(); }
Vec2 endTangent(const FreeChain& c) {
  return (c.points[c.points.size() - 2] - c.points.back()).normalized();
}

// Forces at the two ends of a free chain that balance the suction its water region feels as
// if the chain were a meniscus: they sum to Sm perpLeft(b - a) and have the torque
// Sm |b - a|^2 / 2 about a (what a meniscus of radius r through a and b would carry, whatever
// the chain's shape), and are the nearest such pair to Ts along the chain's end tangents.
std::pair<Vec2, Vec2> closingForces(const FreeChain& chain, Real sm, Real ts) {
  const Vec2 a = chain.points.front(), d = chain.points.back() - a;
  const Vec2 fa0 = ts * startTangent(chain), fb0 = ts * endTangent(chain);
  // Constraints C x = c on x = (fa, fb): fa + fb = F, cross(d, fb) = M.
  const Vec2 force = sm * perpLeft(d);
  const Real torque = 0.5 * sm * d.squaredNorm();
  const Eigen::Vector3d residual(force.x() - fa0.x() - fb0.x(), force.y() - fa0.y() - fb0.y(),
                                 torque - cross(d, fb0));
  Eigen::Matrix3d cct;
  cct << 2, 0, -d.y(), 0, 2, d.x(), -d.y(), d.x(), d.squaredNorm();
  const Eigen::Vector3d lambda = cct.ldlt().solve(residual);
  // x = x0 + C^T lambda, with C = [[1 0 1 0], [0 1 0 1], [0 0 -dy dx]].
  const Vec2 fa = fa0 + Vec2(lambda(0), lambda(1));
  const Vec2 fb = fb0 + Vec2(lambda(0) - d.y() * lambda(2), lambda(1) + d.x() * lambda(2));
  return {fa, fb};
}

// A chain no longer than a few widths of the contact band: the hop across the band where a half
// bridge ends at a contact (or a round-off detour), not an interface.
bool closesContact(const FreeChain& chain, Real band) {
  Real length = 0;
  for (std::size_t i = 1; i < chain.points.size(); ++i)
    length += (chain.points[i] - chain.points[i - 1]).norm();
  return length <= 4 * band;
}

}  // namespace

std::vector<UnbalancedChain> addWaterForces(const WaterBoundary& boundary,
                                            const std::vector<Meniscus>& menisci,
                                            const std::vector<CapillaryBody>& bodies, Real radius,
                                            Real surfaceTension, Real contactTolerance,
                                            Real tolerance, CapillaryResult& out) {
  const Real sm = surfaceTension / radius;
  out.bodies.assign(bodies.size(), {});
  out.loads.clear();
  for (std::size_t b = 0; b < bodies.size(); ++b)
    out.bodies[b].perimeter = bodies[b].shape.perimeter();
  // Records force f at `at` on a body, adds its torque, and returns the body's result.
  auto push = [&](int body, const Vec2& at, const Vec2& f) -> BodyCapillaryResult& {
    BodyCapillaryResult& r = out.bodies[static_cast<std::size_t>(body)];
    r.torque += cross(at - bodies[static_cast<std::size_t>(body)].shape.centroid(), f);
    out.loads.push_back({body, at, f});
    return r;
  };
  // Suction: the water pulls each wetted piece towards itself, along the body's outward normal
  // (the ring runs with the water on its left, so that normal is the piece's left).
  for (const WettedPiece& w : boundary.wetted) {
    const Vec2 f = sm * perpLeft(w.to - w.from);
    BodyCapillaryResult& r = push(w.body, 0.5 * (w.from + w.to), f);
    r.forceSuction += f;
    r.wettedLength += (w.to - w.from).norm();
  }

  std::vector<std::vector<const Meniscus*>> byFirst(bodies.size());
  for (const Meniscus& m : menisci) byFirst[static_cast<std::size_t>(m.first)].push_back(&m);
  std::vector<UnbalancedChain> unbalanced;
  for (const FreeChain& chain : boundary.free) {
    if (chain.startBody < 0) continue;  // a closed loop touches no body
    const Vec2& a = chain.points.front();
    const Vec2& b = chain.points.back();
    if ((b - a).norm() <= 4 * tolerance && chain.startBody == chain.endBody)
      continue;  // air touching one body at a point: its pressure sums to nothing there
    if (closesContact(chain, 2 * contactTolerance + 4 * tolerance)) {
      // Across the band where two bodies touch, or a detour of round-off size along one: its
      // suction goes half to each end.
      const Vec2 f = 0.5 * sm * perpLeft(b - a);
      push(chain.startBody, 0.5 * (a + b), f).forceSuction += f;
      push(chain.endBody, 0.5 * (a + b), f).forceSuction += f;
      continue;
    }
    const auto m = matchingMeniscus(chain, byFirst, radius, tolerance);
    if (!m) {
      const auto [fa, fb] = closingForces(chain, sm, surfaceTension);
      BodyCapillaryResult& ra = push(chain.startBody, a, fa);
      ra.forceTension += fa, ++ra.nContactLines;
      BodyCapillaryResult& rb = push(chain.endBody, b, fb);
      rb.forceTension += fb, ++rb.nContactLines;
      const Real change = std::max((fa - surfaceTension * startTangent(chain)).norm(),
                                   (fb - surfaceTension * endTangent(chain)).norm());
      unbalanced.push_back({chain, -sm * perpLeft(b - a), change});
      continue;
    }
    // Tension pulls each contact line along the meniscus, into it: the arc leaves the first
    // contact clockwise about its centre and arrives at the second.
    const Vec2 f1 = surfaceTension * perpRight(m->pointFirst - m->centre) / radius;
    const Vec2 f2 = surfaceTension * perpLeft(m->pointSecond - m->centre) / radius;
    BodyCapillaryResult& r1 = push(m->first, m->pointFirst, f1);
    r1.forceTension += f1, ++r1.nContactLines;
    BodyCapillaryResult& r2 = push(m->second, m->pointSecond, f2);
    r2.forceTension += f2, ++r2.nContactLines;
    out.menisci.push_back(
        {m->centre, m->pointFirst, m->pointSecond, m->first, m->second, m->sweep});
  }
  out.nMenisci = static_cast<int>(out.menisci.size());

  Real wetGrains = 0, perimeterGrains = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    BodyCapillaryResult& r = out.bodies[b];
    r.force = r.forceSuction + r.forceTension;
    if (!bodies[b].wall) wetGrains += r.wettedLength, perimeterGrains += r.perimeter;
  }
  out.chi = perimeterGrains > 0 ? wetGrains / perimeterGrains : 0;
  return unbalanced;
}

}  // namespace capnmm
