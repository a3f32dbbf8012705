// SPDX-License-Identifier: MIT
// math.hpp: scalar and 2D vector types shared by every capnmm module (SI units, 2D per unit
// thickness).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace capnmm {

using Real = double;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

constexpr Real kPi = 3.14159265358979323846;

/// z-component of the 2D cross product a x b.
inline Real cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// a rotated anticlockwise by 90 degrees.
inline Vec2 perpLeft(const Vec2& a) { return Vec2(-a.y(), a.x()); }

/// a rotated clockwise by 90 degrees.
inline Vec2 perpRight(const Vec2& a) { return Vec2(a.y(), -a.x()); }

/// a rotated anticlockwise by angle [rad].
inline Vec2 rotate(const Vec2& a, Real angle) {
  const Real c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * a.x() - s * a.y(), s * a.x() + c * a.y());
}

/// Unit vector at polar angle [rad].
inline Vec2 unitAt(Real angle) { return Vec2(std::cos(angle), std::sin(angle)); }

/// Angle wrapped into [0, 2*pi).
inline Real wrapTwoPi(Real a) {
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}

}  // namespace capnmm
