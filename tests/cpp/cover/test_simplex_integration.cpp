// SPDX-License-Identifier: MIT
// test_simplex_integration.cpp: the polygon moments of degree <= 2 equal their closed forms for
// a rectangle and triangles, and transform between origins by the parallel-axis theorem.
#include <gtest/gtest.h>

#include "cover/simplex_integration.hpp"

namespace capnmm {
namespace {

constexpr Real kTol = 1e-13;  // relative

void expectRel(Real got, Real want) { EXPECT_NEAR(got, want, kTol * std::abs(want)) << want; }

TEST(SimplexIntegration, RectangleMomentsMatchClosedForms) {
  const Real a = 0.3e-5, b = 1.7e-5, c = -0.4e-5, d = 0.9e-5;  // [a, b] x [c, d]
  const auto m = polygonMoments({Vec2(a, c), Vec2(b, c), Vec2(b, d), Vec2(a, d)});
  expectRel(m.area, (b - a) * (d - c));
  expectRel(m.x, (b * b - a * a) / 2 * (d - c));
  expectRel(m.y, (d * d - c * c) / 2 * (b - a));
  expectRel(m.xx, (b * b * b - a * a * a) / 3 * (d - c));
  expectRel(m.xy, (b * b - a * a) * (d * d - c * c) / 4);
  expectRel(m.yy, (d * d * d - c * c * c) / 3 * (b - a));
  // About the centroid: w^3 h / 12 and h^3 w / 12, no product moment.
  const Mat2 J = m.centralSecondMoment();
  const Real w = b - a, h = d - c, scale = w * w * w * h;
  EXPECT_NEAR(J(0, 0), w * w * w * h / 12, 1e-12 * scale);
  EXPECT_NEAR(J(1, 1), h * h * h * w / 12, 1e-12 * scale);
  EXPECT_NEAR(J(0, 1), 0, 1e-12 * scale);
  EXPECT_NEAR((m.centroid() - Vec2((a + b) / 2, (c + d) / 2)).norm(), 0, 1e-12 * w);
}

TEST(SimplexIntegration, RightTriangleMomentsMatchClosedForms) {
  const Real a = 2.0e-5, b = 0.7e-5;  // (0,0), (a,0), (0,b)
  const auto m = polygonMoments({Vec2(0, 0), Vec2(a, 0), Vec2(0, b)});
  expectRel(m.area, a * b / 2);
  expectRel(m.x, a * a * b / 6);
  expectRel(m.xx, a * a * a * b / 12);
  expectRel(m.xy, a * a * b * b / 24);
  expectRel(m.yy, a * b * b * b / 12);
}

TEST(SimplexIntegration, GeneralTriangleMomentsMatchVertexFormulas) {
  // integral x^2 = A/6 (sum x_i^2 + sum_{i<j} x_i x_j),
  // integral xy = A/12 (2 sum x_i y_i + sum_{i != j} x_i y_j).
  const Vec2 v[3] = {Vec2(1.1e-5, -0.2e-5), Vec2(2.9e-5, 0.5e-5), Vec2(0.4e-5, 1.8e-5)};
  const auto m = polygonMoments({v[0], v[1], v[2]});
  const Real A = 0.5 * cross(v[1] - v[0], v[2] - v[0]);
  Real sxx = 0, sxy = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (j >= i) sxx += v[i].x() * v[j].x();
      sxy += (i == j ? 2 : 1) * v[i].x() * v[j].y();
    }
  expectRel(m.area, A);
  expectRel(m.xx, A / 6 * sxx);
  expectRel(m.xy, A / 12 * sxy);
}

TEST(SimplexIntegration, MomentsObeyTheParallelAxisTheoremAndOrientation) {
  const std::vector<Vec2> hexagon = {Vec2(3, 0),   Vec2(4, 1),   Vec2(4, 2.5),
                                     Vec2(3, 3.2), Vec2(2, 2.1), Vec2(2.2, 0.6)};
  const Vec2 o(1.5, -0.7);
  const auto m0 = polygonMoments(hexagon);
  const auto mo = polygonMoments(hexagon, o);
  EXPECT_NEAR(mo.area, m0.area, 1e-13 * m0.area);
  EXPECT_NEAR((mo.centroid() - m0.centroid()).norm(), 0, 1e-13);
  EXPECT_NEAR(mo.xx, m0.xx - 2 * o.x() * m0.x + o.x() * o.x() * m0.area, 1e-12 * m0.xx);
  EXPECT_NEAR(mo.xy, m0.xy - o.x() * m0.y - o.y() * m0.x + o.x() * o.y() * m0.area,
              1e-12 * std::abs(m0.xy));
  EXPECT_NEAR((mo.centralSecondMoment() - m0.centralSecondMoment()).norm(), 0,
              1e-11 * m0.centralSecondMoment().norm());
  const std::vector<Vec2> clockwise(hexagon.rbegin(), hexagon.rend());
  EXPECT_NEAR(polygonMoments(clockwise).area, -m0.area, 1e-13 * m0.area);
}

}  // namespace
}  // namespace capnmm
