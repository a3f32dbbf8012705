// SPDX-License-Identifier: MIT
// contact_fixtures.hpp: small polygons and rigid motions for the contact tests.
#pragma once

#include <vector>

#include "core/math.hpp"

namespace capnmm {
namespace contact_test {

/// Axis-aligned rectangle [x0, x0 + w] x [y0, y0 + h], anticlockwise from (x0, y0).
inline std::vector<Vec2> rectangle(Real x0, Real y0, Real w, Real h) {
  return {Vec2(x0, y0), Vec2(x0 + w, y0), Vec2(x0 + w, y0 + h), Vec2(x0, y0 + h)};
}

/// Vertices rotated by `angle` [rad] about the origin, then shifted by `shift` [m].
inline std::vector<Vec2> moved(std::vector<Vec2> v, Real angle, const Vec2& shift) {
  for (auto& p : v) p = rotate(p, angle) + shift;
  return v;
}

}  // namespace contact_test
}  // namespace capnmm
