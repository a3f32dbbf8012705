// SPDX-License-Identifier: MIT
// test_volume_control.cpp: the volume-controlled solve inverts waterAreaAt(r): the returned r
// reproduces the target area (1e-6 relative), matches the closed forms, and a warm start from a
// nearby radius needs fewer area evaluations than a cold start.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace capnmm {
namespace {

using reference::polygonPairWedge;
using scene::relErr;

constexpr Real kR = 1e-5;
constexpr Real kTs = 0.07275;
constexpr Real kDeg = kPi / 180;

CapillarySolver clusterSolver() {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  return CapillarySolver(scene::squareCluster(kR, 36, 0.0), o);
}

TEST(VolumeControl, SolvedRadiusReproducesTargetArea) {
  const CapillarySolver solver = clusterSolver();
  for (Real rr : {0.05, 0.2, 0.35}) {
    const Real rTrue = rr * kR;
    const Real target = 8 * polygonPairWedge(kR, 36, 0.0, rTrue, kTs).area;
    const CapillaryResult res = solver.solveWaterArea(target);
    EXPECT_TRUE(res.areaMatched) << "r/R = " << rr;
    EXPECT_LT(relErr(solver.waterAreaAt(res.radius), target), 1e-6)
        << "r/R = " << rr << ": area(r) " << solver.waterAreaAt(res.radius) << " vs " << target;
    EXPECT_LT(relErr(res.waterArea, target), 1e-6) << "r/R = " << rr;
    // the area is accurate to 0.5 % and dA/dr ~ A/r, so r is accurate to about 1 %
    EXPECT_LT(relErr(res.radius, rTrue), 0.01) << "r/R = " << rr << ": r = " << res.radius;
    EXPECT_GT(res.iterations, 0);
    EXPECT_NEAR(res.suction, kTs / res.radius, 1e-9 * res.suction);
  }
}

TEST(VolumeControl, SolvedRadiusMatchesTwoDiskClosedForm) {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  const Real theta = 20 * kDeg;
  const CapillarySolver solver(scene::polygonPair(kR, 720, 0.1 * kR, theta), o);
  for (Real rr : {0.2, 1.0}) {
    const Real rTrue = rr * kR;
    const Real target = reference::diskPair(kR, 0.1 * kR, theta, rTrue, kTs).areaBridge;
    const CapillaryResult res = solver.solveWaterArea(target);
    EXPECT_LT(relErr(solver.waterAreaAt(res.radius), target), 1e-6) << "r/R = " << rr;
    EXPECT_LT(relErr(res.radius, rTrue), 0.01) << "r/R = " << rr << ": r = " << res.radius;
  }
}

TEST(VolumeControl, WarmStartNeedsFewerIterationsThanColdStart) {
  const CapillarySolver solver = clusterSolver();
  const Real target = 8 * polygonPairWedge(kR, 36, 0.0, 0.2 * kR, kTs).area;
  const CapillaryResult first = solver.solveWaterArea(target);
  // the next time step: a slightly different target, warm-started from the last radius
  const Real next = 1.01 * target;
  const CapillaryResult cold = solver.solveWaterArea(next);
  const CapillaryResult warm = solver.solveWaterArea(next, first.radius);
  EXPECT_LT(warm.iterations, cold.iterations)
      << "warm " << warm.iterations << " vs cold " << cold.iterations;
  EXPECT_LT(relErr(warm.radius, cold.radius), 1e-6);
  EXPECT_LT(relErr(solver.waterAreaAt(warm.radius), next), 1e-6);
}

TEST(VolumeControl, WaterTooLittleForTheOnlyBridgeLeavesItOut) {
  // Two disks a gap d apart hold a bridge only from r = d/2 + d^2/(8R), and then at least the
  // area of the pinched bridge: a smaller target lies in the jump of area(r). The bridge cannot
  // form (or, stretched to this gap, has ruptured): no menisci, no water, no forces; a target
  // above the pinched area is matched.
  const Real d = 0.2 * kR;
  const CapillarySolver solver(scene::polygonPair(kR, 720, d, 0), CapillaryOptions{});
  const Real onset = d / 2 + d * d / (8 * kR);
  const Real pinched = solver.waterAreaAt(onset * (1 + 1e-4));
  ASSERT_GT(pinched, 0);
  const CapillaryResult none = solver.solveWaterArea(0.5 * pinched);
  EXPECT_FALSE(none.areaMatched);
  EXPECT_EQ(none.nMenisci, 0);
  EXPECT_EQ(none.waterArea, 0);
  for (const auto& b : none.bodies) EXPECT_EQ(b.force.norm(), 0);
  const CapillaryResult held = solver.solveWaterArea(2 * pinched);
  EXPECT_TRUE(held.areaMatched);
  EXPECT_EQ(held.nMenisci, 2);
  EXPECT_LT(relErr(held.waterArea, 2 * pinched), 1e-6);
}

TEST(VolumeControl, FixedRadiusSolveReportsNoIterations) {
  const CapillarySolver solver = clusterSolver();
  EXPECT_EQ(solver.solveRadius(0.1 * kR).iterations, 0);
}

}  // namespace
}  // namespace capnmm
