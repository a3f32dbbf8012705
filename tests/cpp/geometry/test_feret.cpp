// SPDX-License-Identifier: MIT
// test_feret.cpp: the largest and smallest caliper widths (Feret diameters) of convex polygons
// against closed forms (rectangle, regular n-gons, equilateral triangle), and their invariance
// under rotation, translation and the orientation of the vertex list.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/convex_polygon.hpp"

namespace capnmm {
namespace {

// Regular n-gon of circumradius r about the origin, first vertex at angle `phase`.
std::vector<Vec2> regularPolygon(int n, Real r, Real phase = 0) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) v.push_back(r * unitAt(phase + 2 * kPi * k / n));
  return v;
}

TEST(Feret, RectangleHasTheDiagonalAndTheShortSide) {
  const Real a = 3, b = 1.25;
  const std::vector<Vec2> v{{0, 0}, {a, 0}, {a, b}, {0, b}};
  EXPECT_NEAR(feretMax(v), std::sqrt(a * a + b * b), 1e-14);
  EXPECT_NEAR(feretMin(v), std::min(a, b), 1e-14);
}

// Regular n-gon, circumradius R: the longest chord joins vertices floor(n/2) steps apart,
// 2 R sin(pi floor(n/2) / n) (2 R for even n, 2 R cos(pi / 2n) for odd n); the narrowest
// caliper rests on an edge and touches the opposite edge (even n: twice the apothem,
// 2 R cos(pi / n)) or the opposite vertex (odd n: apothem + R, R (1 + cos(pi / n))).
TEST(Feret, RegularPolygonsMatchTheirClosedForms) {
  const Real r = 0.7;
  for (int n = 3; n <= 12; ++n) {
    SCOPED_TRACE(n);
    const std::vector<Vec2> v = regularPolygon(n, r, 0.3);
    EXPECT_NEAR(feretMax(v), 2 * r * std::sin(kPi * (n / 2) / n), 1e-14);
    const Real apothem = r * std::cos(kPi / n);
    EXPECT_NEAR(feretMin(v), n % 2 == 0 ? 2 * apothem : r + apothem, 1e-14);
  }
}

TEST(Feret, EquilateralTriangleHasItsSideAndItsHeight) {
  const Real s = 2;
  const std::vector<Vec2> v{{0, 0}, {s, 0}, {0.5 * s, 0.5 * std::sqrt(3.0) * s}};
  EXPECT_NEAR(feretMax(v), s, 1e-14);
  EXPECT_NEAR(feretMin(v), 0.5 * std::sqrt(3.0) * s, 1e-14);
}

TEST(Feret, InvariantUnderRotationTranslationAndOrientation) {
  const std::vector<Vec2> v{{0, 0}, {2, -0.3}, {2.6, 0.9}, {1.1, 1.7}, {-0.4, 1.0}};
  const Real fmax = feretMax(v), fmin = feretMin(v);
  for (const Real angle : {0.1, 1.0, 2.5, 4.0}) {
    const Real c = std::cos(angle), s = std::sin(angle);
    std::vector<Vec2> w;
    for (const Vec2& p : v) w.push_back(Vec2(c * p.x() - s * p.y() + 5, s * p.x() + c * p.y() - 7));
    EXPECT_NEAR(feretMax(w), fmax, 1e-13);
    EXPECT_NEAR(feretMin(w), fmin, 1e-13);
    std::reverse(w.begin(), w.end());
    EXPECT_NEAR(feretMax(w), fmax, 1e-13);
    EXPECT_NEAR(feretMin(w), fmin, 1e-13);
  }
  EXPECT_LT(fmin, fmax);
}

}  // namespace
}  // namespace capnmm
