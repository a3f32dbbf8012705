// SPDX-License-Identifier: MIT
// test_parallel_plates.cpp: a bridge between two parallel plates (long thin rectangles, gap h)
// against doc/derivations.md §2: r* = h / (cos theta1 + cos theta2).
//
// Between finite plates the free meniscus exists only at r = r* exactly (the two plates' centre
// lines y = r cos theta1 and y = h - r cos theta2 coincide there). For r < r* no meniscus spans
// the gap (no water); for r > r* the menisci pin at the plate ends and the water fills the gap.
// So area(r) jumps from 0 to about h * length at r*, and a volume-controlled solve for any target
// inside the jump must return r*.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace capnmm {
namespace {

using scene::relErr;

constexpr Real kH = 2e-6;          // gap [m]
constexpr Real kLength = 40e-6;    // plate length [m] (20 gaps)
constexpr Real kThickness = 2e-6;  // plate thickness [m]
constexpr Real kTs = 0.07275;
constexpr Real kDeg = kPi / 180;

CapillarySolver platesSolver(Real t1, Real t2) {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  return CapillarySolver(scene::parallelPlates(kH, kLength, kThickness, t1, t2), o);
}

void checkPlateRadius(Real t1, Real t2) {
  const CapillarySolver solver = platesSolver(t1, t2);
  const Real rStar = reference::platesRadius(kH, t1, t2);
  const Real gapArea = kH * kLength;
  for (Real fraction : {0.3, 0.6}) {
    const Real target = fraction * gapArea;
    // the target lies in the jump of area(r) at r*
    EXPECT_LT(solver.waterAreaAt(0.99 * rStar), target);
    EXPECT_GT(solver.waterAreaAt(1.01 * rStar), target);
    const CapillaryResult res = solver.solveWaterArea(target);
    EXPECT_LT(relErr(res.radius, rStar), 0.005)
        << t1 / kDeg << "/" << t2 / kDeg << " deg, fraction " << fraction << ": r = " << res.radius
        << " vs r* = " << rStar;
    if (res.areaMatched) {  // a solver may resolve the degenerate free bridge exactly
      EXPECT_LT(relErr(res.waterArea, target), 1e-3);
    }
  }
}

TEST(ParallelPlates, VolumeControlFindsPlateRadiusForPerfectWetting) { checkPlateRadius(0, 0); }

TEST(ParallelPlates, VolumeControlFindsPlateRadiusForUnequalContactAngles) {
  checkPlateRadius(20 * kDeg, 40 * kDeg);
}

TEST(ParallelPlates, NoWaterBelowPlateRadius) {
  const CapillarySolver solver = platesSolver(20 * kDeg, 40 * kDeg);
  const Real rStar = reference::platesRadius(kH, 20 * kDeg, 40 * kDeg);
  for (Real f : {0.5, 0.9, 0.95, 0.99})
    EXPECT_EQ(solver.waterAreaAt(f * rStar), 0) << "r/r* = " << f;
}

TEST(ParallelPlates, PinnedBridgeFillsTheGapAbovePlateRadius) {
  // theta = 0: above r* = h/2 the menisci pin at the plate-end corners, bulging into the gap by
  // a circular segment of chord h each
  const CapillarySolver solver = platesSolver(0, 0);
  for (Real f : {0.75, 2.0}) {
    const Real r = f * kH;
    const Real expected = reference::platesPinnedArea(kH, kLength, r);
    const CapillaryResult res = solver.solveRadius(r);
    EXPECT_LT(relErr(res.waterArea, expected), 0.005)
        << "r/h = " << f << ": " << res.waterArea << " vs " << expected;
    EXPECT_EQ(res.nMenisci, 2) << "r/h = " << f;
    const Real fy = reference::platesPinnedForce(kH, kLength, r, kTs);
    EXPECT_LT(relErr(res.bodies[0].force.y(), fy), 0.02)
        << "r/h = " << f << ": Fy " << res.bodies[0].force.y() << " vs " << fy;
    EXPECT_LT(std::abs(res.bodies[0].force.x()), 0.02 * fy) << "r/h = " << f;
    // Newton's third law
    EXPECT_LT((res.bodies[0].force + res.bodies[1].force).norm(), 0.02 * fy)
        << "r/h = " << f
        << ": F0 + F1 = " << (res.bodies[0].force + res.bodies[1].force).transpose();
  }
}

TEST(ParallelPlates, BothEndMenisciPullOnThePlates) {
  // unequal contact angles, r > r*: one meniscus at each end of the gap, each with one contact
  // line per plate, and the plates' forces balance
  const CapillarySolver solver = platesSolver(20 * kDeg, 40 * kDeg);
  const Real rStar = reference::platesRadius(kH, 20 * kDeg, 40 * kDeg);
  for (Real f : {1.1, 1.5}) {
    const CapillaryResult res = solver.solveRadius(f * rStar);
    EXPECT_GT(res.waterArea, 0.9 * kH * kLength) << "r/r* = " << f;
    EXPECT_EQ(res.nMenisci, 2) << "r/r* = " << f;
    EXPECT_EQ(res.bodies[0].nContactLines, 2) << "r/r* = " << f;
    EXPECT_EQ(res.bodies[1].nContactLines, 2) << "r/r* = " << f;
    const Vec2 net = res.bodies[0].force + res.bodies[1].force;
    EXPECT_LT(net.norm(), 0.02 * res.bodies[0].force.norm())
        << "r/r* = " << f << ": F0 + F1 = " << net.transpose();
    EXPECT_GT(res.bodies[0].force.y(), 0);
  }
}

}  // namespace
}  // namespace capnmm
