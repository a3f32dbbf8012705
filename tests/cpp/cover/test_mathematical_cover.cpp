// SPDX-License-Identifier: MIT
// test_mathematical_cover.cpp: the mathematical cover is a mesh of anticlockwise equilateral
// triangles of side h that covers the requested box, and a node's star is a regular hexagon.
#include <gtest/gtest.h>

#include <map>

#include "cover_fixtures.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

TEST(MathematicalCover, TrianglesAreAnticlockwiseEquilateralOfSideH) {
  const Real h = 0.3 * kR;
  const MathematicalCover cover({Vec2(-kR, -kR), Vec2(kR, 2 * kR)}, h);
  ASSERT_GT(cover.triangleCount(), 0u);
  for (std::size_t t = 0; t < cover.triangleCount(); ++t) {
    const auto v = cover.triangleVertices(t);
    EXPECT_NEAR(0.5 * cross(v[1] - v[0], v[2] - v[0]), std::sqrt(3.0) / 4 * h * h, 1e-12 * h * h);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR((v[(k + 1) % 3] - v[k]).norm(), h, 1e-12 * h);
  }
}

TEST(MathematicalCover, CoveredBoxContainsTheRequestedBoxAndEveryPointLiesInATriangle) {
  std::mt19937 rng(7);
  for (Real h : {0.17 * kR, 0.5 * kR, 3 * kR}) {
    const Aabb box{Vec2(0.2 * kR, -kR), Vec2(1.9 * kR, 0.4 * kR)};
    const MathematicalCover cover(box, h);
    const Aabb& in = cover.coveredBox();
    EXPECT_LE(in.lo.x(), box.lo.x());
    EXPECT_LE(in.lo.y(), box.lo.y());
    EXPECT_GE(in.hi.x(), box.hi.x());
    EXPECT_GE(in.hi.y(), box.hi.y());
    std::uniform_real_distribution<Real> ux(in.lo.x(), in.hi.x()), uy(in.lo.y(), in.hi.y());
    for (int i = 0; i < 500; ++i) {
      const Vec2 p(ux(rng), uy(rng));
      const std::size_t t = cover.locate(p);
      ASSERT_NE(t, MathematicalCover::npos) << "h " << h << " p " << p.transpose();
      const auto v = cover.triangleVertices(t);
      for (int k = 0; k < 3; ++k) EXPECT_GE(cross(v[(k + 1) % 3] - v[k], p - v[k]), -1e-12 * h * h);
    }
    EXPECT_EQ(cover.locate(in.hi + Vec2(2 * h, 2 * h)), MathematicalCover::npos);
  }
}

TEST(MathematicalCover, InteriorNodeStarIsARegularHexagonOfSixTriangles) {
  const Real h = 0.4 * kR;
  const MathematicalCover cover({Vec2(0, 0), Vec2(3 * kR, 3 * kR)}, h);
  std::map<std::size_t, int> trianglesAround;
  for (std::size_t t = 0; t < cover.triangleCount(); ++t)
    for (std::size_t n : cover.triangle(t)) ++trianglesAround[n];
  int interior = 0;
  for (const auto& [n, count] : trianglesAround) {
    const std::size_t i = n % cover.columns(), j = n / cover.columns();
    if (i < 1 || j < 1 || i + 2 > cover.columns() || j + 2 > cover.rows()) continue;
    ++interior;
    EXPECT_EQ(count, 6) << "node " << n;
  }
  EXPECT_GT(interior, 10);
  // The star's area: 6 triangles = the hexagon of side h, 3 sqrt(3)/2 h^2.
  const std::size_t centre = 2 * cover.columns() + 2;
  Real area = 0;
  for (std::size_t t = 0; t < cover.triangleCount(); ++t) {
    const auto n = cover.triangle(t);
    if (std::find(n.begin(), n.end(), centre) == n.end()) continue;
    const auto v = cover.triangleVertices(t);
    area += 0.5 * cross(v[1] - v[0], v[2] - v[0]);
    for (const Vec2& p : v) {
      const Real r = (p - cover.node(centre)).norm();
      EXPECT_TRUE(r <= 1e-9 * h || std::abs(r - h) <= 1e-12 * h) << r / h;
    }
  }
  EXPECT_NEAR(area, 1.5 * std::sqrt(3.0) * h * h, 1e-12 * h * h);
}

TEST(MathematicalCover, TrianglesNearABoxIncludeEveryTriangleMeetingIt) {
  const Real h = 0.35 * kR;
  const MathematicalCover cover({Vec2(0, 0), Vec2(4 * kR, 4 * kR)}, h);
  const Aabb box{Vec2(1.1 * kR, 0.7 * kR), Vec2(2.3 * kR, 1.9 * kR)};
  const auto near = cover.trianglesNear(box);
  EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
  for (std::size_t t = 0; t < cover.triangleCount(); ++t) {
    const auto v = cover.triangleVertices(t);
    const Aabb tb{v[0].cwiseMin(v[1]).cwiseMin(v[2]), v[0].cwiseMax(v[1]).cwiseMax(v[2])};
    const bool listed = std::binary_search(near.begin(), near.end(), t);
    EXPECT_EQ(listed, tb.overlaps(box)) << "triangle " << t;
  }
}

TEST(MathematicalCover, NonPositiveOrNonFiniteSpacingIsRejected) {
  const Aabb box{Vec2(0, 0), Vec2(kR, kR)};
  for (Real h :
       {0.0, -1e-6, std::numeric_limits<Real>::infinity(), std::numeric_limits<Real>::quiet_NaN()})
    expectInputError([&] { MathematicalCover(box, h); }, "spacing");
  expectInputError([&] { MathematicalCover(box, 1e-20); }, "spacing");  // absurdly many nodes
  expectInputError([&] { MathematicalCover({Vec2(0, 0), Vec2(-kR, kR)}, 0.1 * kR); }, "box");
}

}  // namespace
}  // namespace capnmm
