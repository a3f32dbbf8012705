// SPDX-License-Identifier: MIT
// reference_geometry.hpp: closed-form capillary references for the acceptance tests (2D, per
// unit thickness, SI); derivations in doc/derivations.md; numpy twin
// tests/python/reference_geometry.py.
//
// Written independently of the solver: it uses only core/math.hpp. Conventions: every meniscus is
// a circular arc of radius r centred on the air side; theta is the contact angle through the
// water; Sm = Ts / r; the force on a body is Sm times each wetted segment along its outward
// normal plus Ts at each contact line, tangent to the meniscus, pointing into the meniscus.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/math.hpp"

namespace capnmm::reference {

// ------------------------------------------------------------------------------------------
// Polygons
// ------------------------------------------------------------------------------------------

/// n vertices (anticlockwise) on the circle of radius R about centre, the first at angle phase.
inline std::vector<Vec2> regularPolygon(const Vec2& centre, Real R, int n, Real phase = 0) {
  std::vector<Vec2> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) v.push_back(centre + R * unitAt(phase + 2 * kPi * k / n));
  return v;
}

/// Area of the regular n-gon inscribed in the circle of radius R.
inline Real regularPolygonArea(Real R, int n) { return 0.5 * n * R * R * std::sin(2 * kPi / n); }

/// Shoelace area of a closed ring (positive when anticlockwise).
inline Real ringArea(const std::vector<Vec2>& ring) {
  Real a = 0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) a += cross(ring[i], ring[(i + 1) % n]);
  return 0.5 * a;
}

/// Closest point of the boundary of the anticlockwise convex polygon `poly` to p, and whether p
/// lies inside.
struct ClosestPoint {
  Vec2 point{0, 0};
  Real distance = 0;  ///< 0 when p is inside
};
inline ClosestPoint closestPoint(const std::vector<Vec2>& poly, const Vec2& p) {
  ClosestPoint best;
  best.distance = std::numeric_limits<Real>::infinity();
  bool inside = true;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    if (cross(e, p - a) < 0) inside = false;
    const Real t = std::clamp((p - a).dot(e) / e.squaredNorm(), Real(0), Real(1));
    const Vec2 q = a + t * e;
    const Real d = (p - q).norm();
    if (d < best.distance) best = {q, d};
  }
  if (inside) best.distance = 0;
  return best;
}

/// Area between a circular arc of radius r and angle `sweep` [rad] and its chord.
inline Real segmentArea(Real r, Real sweep) {
  if (std::abs(sweep) < 1e-3) {  // sweep - sin(sweep) without cancellation
    const Real s2 = sweep * sweep;
    return 0.5 * r * r * sweep * s2 / 6 * (1 - s2 / 20 * (1 - s2 / 42));
  }
  return 0.5 * r * r * (sweep - std::sin(sweep));
}

// ------------------------------------------------------------------------------------------
// Case 1: two equal disks, radius R, centres 2R + d apart, contact angle theta (doc §1)
// ------------------------------------------------------------------------------------------

/// Smallest r with a bridge (positive neck): 2 R r cos(theta) > L^2 - R^2, L = R + d/2.
inline Real diskPairMinRadius(Real R, Real d, Real theta) {
  if (std::cos(theta) <= 0) return std::numeric_limits<Real>::infinity();
  const Real L = R + 0.5 * d;
  return (L * L - R * R) / (2 * R * std::cos(theta));
}

/// The bridge between disks centred at (-L, 0) and (L, 0), L = R + d/2.
struct DiskPairBridge {
  bool valid = false;     ///< alpha > 0 and a positive neck
  Real D = 0;             ///< |O - C| = sqrt(R^2 + r^2 + 2 R r cos(theta)) [m]
  Real h = 0;             ///< height of the upper meniscus centre above the line of centres [m]
  Real alpha = 0;         ///< half-filling angle [rad]
  Real neck = 0;          ///< half-width of the neck, h - r [m]
  Real sweep = 0;         ///< arc angle of one meniscus, pi - 2 (alpha + theta) [rad]
  Real areaMeniscus = 0;  ///< water on one side of the line of centres [m^2]
  Real areaBridge = 0;    ///< both sides [m^2]
  Real forceSuction = 0;  ///< on the left disk, along +x: Sm 2 R sin(alpha) [N/m]
  Real forceTension = 0;  ///< 2 Ts sin(alpha + theta) [N/m]
  Real force = 0;         ///< suction + tension = 2 Ts h / r [N/m]
  Real wettedLength = 0;  ///< 2 R alpha on each disk [m]
  Vec2 contactUpperLeft{0, 0};
  Vec2 centreUpper{0, 0};
};

inline DiskPairBridge diskPair(Real R, Real d, Real theta, Real r, Real Ts = 0.07275) {
  DiskPairBridge b;
  const Real L = R + 0.5 * d;
  const Real D2 = R * R + r * r + 2 * R * r * std::cos(theta);
  if (D2 <= L * L) return b;
  b.D = std::sqrt(D2);
  b.h = std::sqrt(D2 - L * L);
  const Real beta = std::atan2(b.h, L);
  const Real gamma = std::atan2(r * std::sin(theta), R + r * std::cos(theta));
  b.alpha = beta - gamma;
  b.neck = b.h - r;
  b.valid = b.alpha > 0 && b.neck > 0;
  const Real top = 2 * (L - R * std::cos(b.alpha));
  const Real trapezoid = 0.5 * (d + top) * R * std::sin(b.alpha);
  b.sweep = kPi - 2 * (b.alpha + theta);
  b.areaMeniscus = trapezoid - 2 * segmentArea(R, b.alpha) - segmentArea(r, b.sweep);
  b.areaBridge = 2 * b.areaMeniscus;
  b.forceSuction = Ts / r * 2 * R * std::sin(b.alpha);
  b.forceTension = 2 * Ts * std::sin(b.alpha + theta);
  b.force = b.forceSuction + b.forceTension;
  b.wettedLength = 2 * R * b.alpha;
  b.contactUpperLeft = Vec2(-L + R * std::cos(b.alpha), R * std::sin(b.alpha));
  b.centreUpper = Vec2(0, b.h);
  return b;
}

/// theta = 0, d = 0: r = R (sec(alpha) - 1).
inline Real touchingDisksRadius(Real R, Real alpha) { return R * (1 / std::cos(alpha) - 1); }
/// Inverse: alpha = arccos(R / (R + r)).
inline Real touchingDisksAlpha(Real R, Real r) { return std::acos(R / (R + r)); }
/// theta = 0, d = 0: A_m = R^2 [tan a - a - (sec a - 1)^2 (pi/2 - a)] (one meniscus).
inline Real touchingDisksMeniscusArea(Real R, Real alpha) {
  const Real s = 1 / std::cos(alpha) - 1;
  return R * R * (std::tan(alpha) - alpha - s * s * (0.5 * kPi - alpha));
}
/// theta = 0, d = 0: F = 2 Ts [sin a / (sec a - 1) + sin a].
inline Real touchingDisksForce(Real alpha, Real Ts = 0.07275) {
  return 2 * Ts * (std::sin(alpha) / (1 / std::cos(alpha) - 1) + std::sin(alpha));
}
/// The published 2 Ts [sin a / (sec a - 1) + 1] (tension taken along the line of centres);
/// it exceeds touchingDisksForce by 2 Ts (1 - sin a). Kept for the comparison only.
inline Real publishedTouchingDisksForce(Real alpha, Real Ts = 0.07275) {
  return 2 * Ts * (std::sin(alpha) / (1 / std::cos(alpha) - 1) + 1);
}

// ------------------------------------------------------------------------------------------
// Case 2: parallel plates, gap h, contact angles theta1 (lower), theta2 (upper) (doc §2)
// ------------------------------------------------------------------------------------------

/// r = h / (cos theta1 + cos theta2).
inline Real platesRadius(Real h, Real theta1, Real theta2) {
  return h / (std::cos(theta1) + std::cos(theta2));
}
/// Air between one meniscus and the vertical line through its centre, inside the gap [m^2].
inline Real platesAirPerMeniscus(Real h, Real theta1, Real theta2) {
  const Real r = platesRadius(h, theta1, theta2);
  return 0.5 * r * r *
         (kPi - theta1 - theta2 + std::sin(theta1) * std::cos(theta1) +
          std::sin(theta2) * std::cos(theta2));
}
/// Water of a free bridge whose two meniscus centres are `centreDistance` apart [m^2].
inline Real platesBridgeArea(Real h, Real theta1, Real theta2, Real centreDistance) {
  return h * centreDistance - 2 * platesAirPerMeniscus(h, theta1, theta2);
}
/// Same, from the wetted length on the lower plate.
inline Real platesBridgeAreaFromWetted(Real h, Real theta1, Real theta2, Real wetted1) {
  const Real r = platesRadius(h, theta1, theta2);
  return platesBridgeArea(h, theta1, theta2, wetted1 + 2 * r * std::sin(theta1));
}
/// Force on the lower plate towards the upper one: Sm wetted1 + 2 Ts sin(theta1) [N/m].
inline Real platesForce(Real h, Real theta1, Real theta2, Real wetted1, Real Ts = 0.07275) {
  return Ts / platesRadius(h, theta1, theta2) * wetted1 + 2 * Ts * std::sin(theta1);
}
/// theta = 0 on both plates, r > h/2: the gap of length plateLength filled, menisci pinned at
/// both ends' corners [m^2].
inline Real platesPinnedArea(Real h, Real plateLength, Real r) {
  return h * plateLength - 2 * segmentArea(r, 2 * std::asin(h / (2 * r)));
}
/// Same bridge: force on the lower plate towards the upper one, suction on the whole face plus
/// the normal part sqrt(1 - (h / 2r)^2) of the tension at both pinned corners [N/m].
inline Real platesPinnedForce(Real h, Real plateLength, Real r, Real Ts = 0.07275) {
  const Real s = h / (2 * r);
  return Ts / r * plateLength + 2 * Ts * std::sqrt(1 - s * s);
}

// ------------------------------------------------------------------------------------------
// Cases 3 and 5: touching disk clusters (doc §3, §5)
// ------------------------------------------------------------------------------------------

inline Real fourDisksPoreArea(Real R) { return (4 - kPi) * R * R; }
/// Menisci meet at alpha = 45 deg: r = R (sqrt 2 - 1), the central pore's inscribed radius.
inline Real fourDisksCriticalRadius(Real R) { return R * (std::sqrt(Real(2)) - 1); }
/// Central pore: Sr = 4 A_m / ((4 - pi) R^2), alpha < 45 deg.
inline Real fourDisksSaturationCentralPore(Real alpha) {
  return 4 * touchingDisksMeniscusArea(1, alpha) / (4 - kPi);
}
/// Published: Sr = 2 / (4 - pi) [...] = 8 A_m / (16 R^2 - 4 pi R^2) (the 4R x 4R square).
inline Real fourDisksSaturationPublished(Real alpha) {
  return 2 * touchingDisksMeniscusArea(1, alpha) / (4 - kPi);
}
inline Real threeDisksPoreArea(Real R) { return (std::sqrt(Real(3)) - 0.5 * kPi) * R * R; }
/// The three menisci meet at alpha = 30 deg: r = R (2 / sqrt 3 - 1), the inscribed radius.
inline Real threeDisksCriticalRadius(Real R) { return R * (2 / std::sqrt(Real(3)) - 1); }

/// Central pore of four regular n-gons (n divisible by 4, vertex at angle 0) at (+-R, +-R).
inline Real fourPolygonsPoreArea(Real R, int n) { return 4 * R * R - regularPolygonArea(R, n); }
/// Its inscribed radius: sqrt(2) R minus the support distance of the n-gon towards the centre.
inline Real fourPolygonsPoreInscribedRadius(Real R, int n) {
  const Vec2 c(R, R);
  return closestPoint(regularPolygon(c, R, n), Vec2(0, 0)).distance;
}
/// Central pore of three regular n-gons (n divisible by 6, vertex at angle 0) at the corners
/// of the equilateral triangle (0,0), (2R,0), (R, sqrt3 R): triangle minus three 60-deg sectors.
inline Real threePolygonsPoreArea(Real R, int n) {
  return std::sqrt(Real(3)) * R * R - 0.5 * regularPolygonArea(R, n);
}

// ------------------------------------------------------------------------------------------
// Case 4: exact wedge between two mirror-image regular n-gons, theta = 0 (doc §4)
// ------------------------------------------------------------------------------------------

struct PolygonWedge {
  bool valid = false;  ///< a positive neck (y0 > r)
  Real area = 0;       ///< water of one meniscus wedge [m^2]
  Real y0 = 0;         ///< meniscus centre height above the line of centres [m]
  Vec2 contact{0, 0};  ///< contact point on polygon 1 (upper side)
  Real sweep = 0;      ///< arc angle [rad]
  Real force = 0;      ///< on polygon 1 along +x, both menisci: 2 Ts y0 / r [N/m]
};

/// Polygon 1: regularPolygon((0,0), R, n, 0); polygon 2: the same about (2R + gap, 0) (n even:
/// they touch vertex to vertex when gap = 0). The meniscus centre lies on x = R + gap/2; its
/// height y0 solves dist(O, polygon 1) = r (bisection; the distance grows with y0). The wedge is
/// the ring axis -> polygon 2 -> Q2 -> Q1 -> polygon 1 -> axis minus the arc's segment.
inline PolygonWedge polygonPairWedge(Real R, int n, Real gap, Real r, Real Ts = 0.07275) {
  PolygonWedge w;
  const Real xm = R + 0.5 * gap;
  if (n % 2 != 0 || r <= 0.5 * gap) return w;
  const std::vector<Vec2> p1 = regularPolygon(Vec2(0, 0), R, n);
  Real lo = 0, hi = 4 * (R + r);
  for (int it = 0; it < 200; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (closestPoint(p1, Vec2(xm, mid)).distance < r ? lo : hi) = mid;
  }
  w.y0 = 0.5 * (lo + hi);
  const Vec2 o(xm, w.y0);
  const Vec2 q1 = closestPoint(p1, o).point;
  const Vec2 q2(2 * xm - q1.x(), q1.y());
  const Real psi = std::atan2(q1.y(), q1.x());
  std::vector<Real> between;  // polar angles of polygon-1 vertices strictly between axis and Q1
  for (int k = 1; k < n; ++k) {
    const Real a = 2 * kPi * k / n;
    if (a < psi - 1e-14) between.push_back(a);
  }
  std::vector<Vec2> ring{Vec2(R, 0), Vec2(2 * xm - R, 0)};
  for (Real a : between) ring.emplace_back(2 * xm - R * std::cos(a), R * std::sin(a));
  ring.push_back(q2);
  ring.push_back(q1);
  for (auto it = between.rbegin(); it != between.rend(); ++it)
    ring.emplace_back(R * std::cos(*it), R * std::sin(*it));
  const Real a1 = std::atan2(q1.y() - w.y0, q1.x() - xm);
  const Real a2 = std::atan2(q2.y() - w.y0, q2.x() - xm);
  w.sweep = wrapTwoPi(a2 - a1);
  w.area = ringArea(ring) - segmentArea(r, w.sweep);
  w.contact = q1;
  w.force = 2 * Ts * w.y0 / r;
  w.valid = w.y0 > r;
  return w;
}

}  // namespace capnmm::reference
