// SPDX-License-Identifier: MIT
// test_polygon_clip.cpp: clipping a convex ring by a convex polygon keeps exactly the common
// part (its area is the intersection area, its points lie in both).
#include <gtest/gtest.h>

#include <random>

#include "geometry/polygon_clip.hpp"

namespace capnmm {
namespace {

TEST(PolygonClip, ClippedRingIsTheIntersectionOfBoth) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-1, 1);
  const auto randomConvex = [&](const Vec2& c) {
    std::vector<Real> a(7);
    for (auto& x : a) x = (u(rng) + 1) * kPi;
    std::sort(a.begin(), a.end());
    std::vector<Vec2> v;
    for (Real x : a) v.push_back(c + unitAt(x));
    return v;
  };
  for (int trial = 0; trial < 50; ++trial) {
    const ConvexPolygon a(randomConvex(Vec2(u(rng), u(rng))), "a");
    const ConvexPolygon b(randomConvex(Vec2(u(rng), u(rng))), "b");
    const auto ring = clipConvexRing(a.vertices(), b, 1e-14);
    const Real want = intersectionArea(a, b);
    const Real got = ring.size() >= 3 ? signedArea(ring) : 0;
    EXPECT_NEAR(got, want, 1e-13);
    for (const Vec2& p : ring) {
      EXPECT_LE(a.signedDistance(p), 1e-12);
      EXPECT_LE(b.signedDistance(p), 1e-12);
    }
  }
}

TEST(PolygonClip, DisjointRingsGiveNothingAndAContainedRingIsUnchanged) {
  const ConvexPolygon big({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)}, "big");
  const std::vector<Vec2> small = {Vec2(1, 1), Vec2(2, 1), Vec2(1.5, 2)};
  EXPECT_EQ(clipConvexRing(small, big, 1e-12), small);
  const std::vector<Vec2> away = {Vec2(5, 5), Vec2(6, 5), Vec2(5.5, 6)};
  EXPECT_LT(clipConvexRing(away, big, 1e-12).size(), 3u);
  // Sharing an edge only: zero area.
  const std::vector<Vec2> touching = {Vec2(4, 1), Vec2(5, 1), Vec2(4, 2)};
  const auto r = clipConvexRing(touching, big, 1e-12);
  EXPECT_NEAR(r.size() >= 3 ? signedArea(r) : 0, 0, 1e-15);
}

}  // namespace
}  // namespace capnmm
