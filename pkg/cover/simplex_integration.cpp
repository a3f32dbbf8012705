// SPDX-License-Identifier: MIT
#include "cover/simplex_integration.hpp"

namespace capnmm {

Mat2 PolygonMoments::centralSecondMoment() const {
  const Real cx = x / area, cy = y / area;
  Mat2 j;
  j(0, 0) = xx - area * cx * cx;
  j(0, 1) = j(1, 0) = xy - area * cx * cy;
  j(1, 1) = yy - area * cy * cy;
  return j;
}

PolygonMoments polygonMoments(const std::vector<Vec2>& ring, const Vec2& origin) {
  // Triangle (0, a, b) with c = a x b: integral of 1 = c/2, of x = c (ax + bx)/6, of x^2 =
  // c (ax^2 + ax bx + bx^2)/12, of xy = c (2 ax ay + ax by + bx ay + 2 bx by)/24.
  PolygonMoments m;
  m.origin = origin;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i] - origin, b = ring[(i + 1) % n] - origin;
    const Real c = cross(a, b);
    m.area += c;
    m.x += c * (a.x() + b.x());
    m.y += c * (a.y() + b.y());
    m.xx += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
    m.yy += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
    m.xy += c * (2 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2 * b.x() * b.y());
  }
  m.area /= 2;
  m.x /= 6;
  m.y /= 6;
  m.xx /= 12;
  m.yy /= 12;
  m.xy /= 24;
  return m;
}

}  // namespace capnmm
