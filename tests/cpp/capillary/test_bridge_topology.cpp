// SPDX-License-Identifier: MIT
// test_bridge_topology.cpp: where bridges start to exist and how a pore closed by a third body
// fills, against geometry: the bridging radius of two disks across a gap, and force balance
// of a filled three-grain bay.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace capnmm {
namespace {

using scene::relErr;

TEST(BridgeTopology, GapBridgeAppearsOnlyOnceItsMenisciStopCrossing) {
  // Two disks R, gap d, theta = 0: the meniscus centres sit at height h with
  // h^2 = (R + r)^2 - (R + d/2)^2; the two arcs clear the neck (a bridge exists) when h > r,
  // i.e. r > d/2 + d^2 / (8R). Between d/2 and that radius the CTs cross but the menisci
  // cross each other in the neck: no water.
  const Real R = 1e-5, d = 0.1 * R;
  const CapillarySolver solver(scene::polygonPair(R, 720, d, 0), CapillaryOptions{});
  const Real onset = d / 2 + d * d / (8 * R);
  EXPECT_EQ(solver.waterAreaAt(0.5 * (d / 2 + onset)), 0);
  EXPECT_EQ(solver.waterAreaAt(0.998 * onset), 0);
  EXPECT_GT(solver.waterAreaAt(1.01 * onset), 0);
}

TEST(BridgeTopology, BayClosedByASpanningMeniscusFillsAndBalances) {
  // From r = 0.527 the 0-2 meniscus spans the mouth of the bay (its twin would cross it), the
  // pocket behind it holds no air disk of radius r and fills. The water is then bounded by
  // surviving menisci only, so the forces on the three grains sum to zero.
  const CapillarySolver solver(scene::bay(), CapillaryOptions{});
  for (Real r : {0.55, 0.6}) {
    const CapillaryResult res = solver.solveRadius(r);
    Vec2 sum(0, 0);
    Real largest = 0;
    for (const auto& b : res.bodies) sum += b.force, largest = std::max(largest, b.force.norm());
    EXPECT_LT(sum.norm(), 1e-9 * largest) << "r = " << r;
    // A point deep in the bay is water.
    const Vec2 inBay(-0.75, 0.9);
    const bool wet = std::any_of(res.water.begin(), res.water.end(), [&](const WaterPolygon& w) {
      return insideRing(w.outer, inBay) &&
             std::none_of(w.holes.begin(), w.holes.end(),
                          [&](const Ring& h) { return insideRing(h, inBay); });
    });
    EXPECT_TRUE(wet) << "r = " << r;
  }
}

TEST(BridgeTopology, PocketClosedByNonWettingWallsStaysAir) {
  // Two touching disks in the corner of a dry box (theta = pi walls, touching each other): the
  // pocket between disk 0 and the two walls holds no air disk above r = R (sqrt 2 - 1)^2 =
  // 0.172 R, but no meniscus and no water reaches it, so it stays air. At r = 0.2 R (below the
  // 0.25 R of the pocket between both disks and the floor) the water is the disks' bridge alone:
  // the same area and forces as without the walls, and no force on the walls.
  const Real R = 1e-5, t = 0.5 * R, r = 0.2 * R;
  std::vector<CapillaryBody> bodies = {
      scene::polygonBody(reference::regularPolygon(Vec2(R, R), R, 720), 0, "grain 0"),
      scene::polygonBody(reference::regularPolygon(Vec2(3 * R, R), R, 720), 0, "grain 1")};
  const CapillaryResult alone = CapillarySolver(bodies, CapillaryOptions{}).solveRadius(r);
  bodies.push_back(scene::polygonBody(scene::squareRing(-t, -t, 6 * R, 0), kPi, "floor", true));
  bodies.push_back(scene::polygonBody(scene::squareRing(-t, 0, 0, 4 * R), kPi, "wall", true));
  const CapillaryResult boxed = CapillarySolver(bodies, CapillaryOptions{}).solveRadius(r);
  EXPECT_EQ(boxed.menisci.size(), alone.menisci.size());
  EXPECT_LT(relErr(boxed.waterArea, alone.waterArea), 1e-9);
  for (int i = 0; i < 2; ++i)
    EXPECT_LT((boxed.bodies[i].force - alone.bodies[i].force).norm(),
              1e-9 * alone.bodies[i].force.norm());
  for (int i = 2; i < 4; ++i) {
    EXPECT_EQ(boxed.bodies[i].force.norm(), 0) << "body " << i;
    EXPECT_EQ(boxed.bodies[i].wettedLength, 0) << "body " << i;
  }
}

TEST(BridgeTopology, SaturationOfAnOpenClusterCountsOnlyTheEnclosedPore) {
  // No domain: the pore space is the bay the grains and their 0-2 throat enclose. Once it is
  // full, water outside the mouth must not push Sr above 1.
  const CapillarySolver solver(scene::bay(), CapillaryOptions{});
  for (Real r : {0.6, 0.8, 1.2}) {
    const CapillaryResult res = solver.solveRadius(r);
    ASSERT_TRUE(res.saturation.has_value());
    EXPECT_NEAR(*res.saturation, 1.0, 1e-9) << "r = " << r;
    EXPECT_GT(res.waterArea, *res.poreArea) << "r = " << r;  // the rest sits outside the mouth
  }
}

TEST(BridgeTopology, OutputHoldsNoRoundOffSlivers) {
  // Four touching 36-gons past pore filling: every listed water polygon has a real area.
  const Real R = 1e-5;
  const CapillarySolver solver(scene::squareCluster(R, 36, 0), CapillaryOptions{});
  for (Real rr : {0.5, 0.818}) {
    const CapillaryResult res = solver.solveRadius(rr * R);
    for (const WaterPolygon& w : res.water)
      EXPECT_GT(std::abs(signedArea(w.outer)), 1e-6 * R * R) << "r/R = " << rr;
  }
}

TEST(BridgeTopology, GrainReachingIntoABridgeIsNotCountedAsWater) {
  // Two unit squares face to face across a gap h = 0.1 (pinned bridge, theta = 0, r = 0.3) and
  // a small square C half sunk into the left face, sticking 0.05 into the gap: the water is the
  // pinned bridge minus the part of C in the gap, 0.05 x 0.1.
  const Real h = 0.1, r = 0.3;
  const std::vector<CapillaryBody> bodies = {
      scene::polygonBody(scene::squareRing(0, 0, 1, 1), 0, "A"),
      scene::polygonBody(scene::squareRing(1 + h, 0, 2 + h, 1), 0, "B"),
      scene::polygonBody(scene::squareRing(0.95, 0.45, 1.05, 0.55), 0, "C")};
  CapillaryOptions o;
  o.maxOverlap = 0.6;
  const CapillarySolver solver(bodies, o);
  const Real expected = reference::platesPinnedArea(h, 1.0, r) - 0.05 * 0.1;
  EXPECT_LT(relErr(solver.solveRadius(r).waterArea, expected), 1e-6);
}

}  // namespace
}  // namespace capnmm
