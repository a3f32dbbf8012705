// SPDX-License-Identifier: MIT
// cover_fixtures.hpp: grains, materials and helpers shared by the cover tests (SI units; grains
// of the paper's size, R = 0.01 mm).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "cover/elastic_material.hpp"
#include "cover/mathematical_cover.hpp"
#include "cover/physical_cover.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm::cover_test {

constexpr Real kR = 1e-5;  ///< grain size of the paper's Case 1 [m]

/// Axis-aligned square [x0, x0 + s] x [y0, y0 + s].
inline ConvexPolygon square(Real x0, Real y0, Real s) {
  return ConvexPolygon({Vec2(x0, y0), Vec2(x0 + s, y0), Vec2(x0 + s, y0 + s), Vec2(x0, y0 + s)},
                       "square");
}

/// Regular n-gon of circumradius r about c, vertex 0 at polar angle `rotation` [rad].
inline ConvexPolygon regularPolygon(const Vec2& c, Real r, int n, Real rotation = 0) {
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) v.push_back(c + r * unitAt(rotation + 2 * kPi * i / n));
  return ConvexPolygon(v, "regular polygon");
}

/// Random convex polygon: n points at sorted random angles on the circle (c, r).
inline ConvexPolygon randomConvexPolygon(std::mt19937& rng, const Vec2& c, Real r, int n) {
  std::uniform_real_distribution<Real> angle(0, 2 * kPi);
  std::vector<Real> a(n);
  for (auto& x : a) x = angle(rng);
  std::sort(a.begin(), a.end());
  std::vector<Vec2> v;
  for (Real x : a) v.push_back(c + r * unitAt(x));
  return ConvexPolygon(v, "random polygon");
}

/// A cover of spacing h over the grain's bounding box.
inline MathematicalCover coverFor(const ConvexPolygon& grain, Real h) {
  return MathematicalCover(grain.aabb(), h);
}

/// Uniform random point inside the grain (rejection sampling in its bounding box).
inline Vec2 randomPointIn(std::mt19937& rng, const ConvexPolygon& grain) {
  std::uniform_real_distribution<Real> ux(grain.aabb().lo.x(), grain.aabb().hi.x());
  std::uniform_real_distribution<Real> uy(grain.aabb().lo.y(), grain.aabb().hi.y());
  for (;;) {
    const Vec2 p(ux(rng), uy(rng));
    if (grain.signedDistance(p) < 0) return p;
  }
}

/// Quartz-like grain material [Pa, -, kg/m^3].
inline ElasticMaterial quartz(PlaneModel model = PlaneModel::PlaneStrain) {
  return ElasticMaterial(70e9, 0.25, 2650, model);
}

/// Runs f and expects an InputError whose message starts with `field`.
template <class F>
void expectInputError(F&& f, const std::string& field) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(field, 0), 0u) << "message: " << e.what();
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than InputError: " << e.what();
    return;
  }
  ADD_FAILURE() << "no InputError thrown (expected one naming " << field << ")";
}

}  // namespace capnmm::cover_test
