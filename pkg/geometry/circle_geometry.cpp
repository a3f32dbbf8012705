// SPDX-License-Identifier: MIT
#include "geometry/circle_geometry.hpp"

#include <algorithm>

namespace capnmm {

bool Arc::containsAngle(Real angle, Real tol) const {
  const Real u = wrapTwoPi(angle - start);
  return u <= sweep + tol || u >= 2 * kPi - tol;
}

std::vector<Vec2> intersectSegments(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                                    Real tol) {
  const Vec2 e = b - a, f = d - c;
  const Real den = cross(e, f);
  if (std::abs(den) <= 1e-14 * e.norm() * f.norm()) return {};
  const Real t = cross(c - a, f) / den, u = cross(c - a, e) / den;
  if (t < -tol || t > 1 + tol || u < -tol || u > 1 + tol) return {};
  return {a + t * e};
}

std::vector<Real> segmentCircleParameters(const Vec2& a, const Vec2& b, const Vec2& centre,
                                          Real radius) {
  const Vec2 e = b - a, w = a - centre;
  const Real A = e.squaredNorm(), B = 2 * e.dot(w), C = w.squaredNorm() - radius * radius;
  if (A <= 0) return {};
  const Real disc = B * B - 4 * A * C;
  if (disc < 0) return {};
  const Real s = std::sqrt(disc);
  // Numerically stable roots of A t^2 + B t + C.
  const Real q = -0.5 * (B + (B >= 0 ? s : -s));
  std::vector<Real> t;
  if (q != 0) t.push_back(C / q);
  t.push_back(q / A);
  std::sort(t.begin(), t.end());
  return t;
}

std::vector<Vec2> intersectSegmentArc(const Vec2& a, const Vec2& b, const Arc& arc, Real tol) {
  std::vector<Vec2> out;
  const Real angTol = tol;
  for (Real t : segmentCircleParameters(a, b, arc.centre, arc.radius)) {
    if (t < -tol || t > 1 + tol) continue;
    const Vec2 p = a + t * (b - a);
    const Vec2 d = p - arc.centre;
    if (arc.containsAngle(std::atan2(d.y(), d.x()), angTol)) out.push_back(p);
  }
  return out;
}

std::vector<Vec2> intersectArcs(const Arc& p, const Arc& q, Real tol) {
  const Vec2 d = q.centre - p.centre;
  const Real dist = d.norm();
  if (dist <= 0 || dist > p.radius + q.radius || dist < std::abs(p.radius - q.radius)) return {};
  const Real x = (dist * dist + p.radius * p.radius - q.radius * q.radius) / (2 * dist);
  const Real h = std::sqrt(std::max(Real(0), p.radius * p.radius - x * x));
  const Vec2 ex = d / dist, ey = perpLeft(ex);
  std::vector<Vec2> out;
  for (Real sign : {-1.0, 1.0}) {
    const Vec2 pt = p.centre + x * ex + sign * h * ey;
    const Vec2 dp = pt - p.centre, dq = pt - q.centre;
    if (p.containsAngle(std::atan2(dp.y(), dp.x()), tol) &&
        q.containsAngle(std::atan2(dq.y(), dq.x()), tol))
      out.push_back(pt);
    if (h == 0) break;
  }
  return out;
}

std::vector<Vec2> areaPreservingArcInterior(const Vec2& centre, Real radius, Real fromAngle,
                                            Real sweep, Real step) {
  const int n = std::max(2, static_cast<int>(std::ceil(sweep / step)));
  const Real delta = sweep / n, s = std::sin(delta);
  // Fan area with end vertices at `radius` and interior ones at rho:
  // 0.5 * (2 radius rho + (n - 2) rho^2) sin(delta) = 0.5 radius^2 sweep.
  const Real a = (n - 2) * s, b = 2 * radius * s, c = -radius * radius * sweep;
  const Real rho = a > 0 ? (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a) : -c / b;
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n - 1));
  const Real cd = std::cos(delta);
  Vec2 u = unitAt(fromAngle);
  for (int k = 1; k < n; ++k) {
    u = Vec2(cd * u.x() + s * u.y(), -s * u.x() + cd * u.y());  // clockwise by delta
    out.push_back(centre + rho * u);
  }
  return out;
}

}  // namespace capnmm
