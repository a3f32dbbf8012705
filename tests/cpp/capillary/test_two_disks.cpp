// SPDX-License-Identifier: MIT
// test_two_disks.cpp: bridge between two equal disks (720-gons) against the closed forms of
// doc/derivations.md §1 (area within 1 %, force within 2 %, Newton's third law).
//
// Polygon effect: the disks are regular 720-gons inscribed in the circle of radius R (vertex at
// angle 0, so they touch vertex to vertex). Their boundary lies at most R (1 - cos(pi/720)) =
// 9.5e-6 R inside the circle; the exact-polygon wedge (reference::polygonPairWedge, theta = 0)
// differs from the disk formula by at most 5e-4 in area and 2e-4 in force over the radii used
// here, far inside the tolerances, so the disk formulas are asserted directly.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace capnmm {
namespace {

using reference::diskPair;
using scene::relErr;

constexpr Real kR = 1e-5;      // disk radius [m] (the published 0.01 mm)
constexpr Real kTs = 0.07275;  // surface tension [N/m]
constexpr int kSides = 720;
constexpr Real kDeg = kPi / 180;

struct Case {
  Real gap;    // [R]
  Real theta;  // [rad]
};

CapillarySolver pairSolver(const Case& c) {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  return CapillarySolver(scene::polygonPair(kR, kSides, c.gap * kR, c.theta), o);
}

const std::vector<Real> kTouchingRadii = {0.02, 0.1, 0.5, 2.0};  // r / R
const std::vector<Real> kGapRadii = {0.1, 0.3, 1.0, 3.0};        // r / R, gap 0.1 R

void checkArea(const Case& c, const std::vector<Real>& radii) {
  const CapillarySolver solver = pairSolver(c);
  for (Real rr : radii) {
    const Real r = rr * kR;
    const auto ref = diskPair(kR, c.gap * kR, c.theta, r, kTs);
    ASSERT_TRUE(ref.valid) << "r/R = " << rr;
    const CapillaryResult res = solver.solveRadius(r);
    EXPECT_LT(relErr(res.waterArea, ref.areaBridge), 0.01)
        << "gap/R = " << c.gap << " theta = " << c.theta / kDeg << " deg, r/R = " << rr << ": area "
        << res.waterArea << " vs " << ref.areaBridge;
    EXPECT_EQ(res.nMenisci, 2) << "r/R = " << rr;
    EXPECT_DOUBLE_EQ(res.radius, r);
    EXPECT_NEAR(res.suction, kTs / r, 1e-9 * kTs / r);
  }
}

void checkForce(const Case& c, const std::vector<Real>& radii) {
  const CapillarySolver solver = pairSolver(c);
  for (Real rr : radii) {
    const Real r = rr * kR;
    const auto ref = diskPair(kR, c.gap * kR, c.theta, r, kTs);
    const CapillaryResult res = solver.solveRadius(r);
    ASSERT_EQ(res.bodies.size(), 2u);
    const Vec2 f0 = res.bodies[0].force, f1 = res.bodies[1].force;
    const std::string where = "gap/R = " + std::to_string(c.gap) +
                              " theta = " + std::to_string(c.theta / kDeg) +
                              " deg, r/R = " + std::to_string(rr);
    // body 0 is pulled towards body 1 (+x), body 1 towards body 0
    EXPECT_LT(relErr(f0.x(), ref.force), 0.02) << where << ": Fx " << f0.x() << " vs " << ref.force;
    EXPECT_LT(relErr(-f1.x(), ref.force), 0.02)
        << where << ": Fx " << f1.x() << " vs " << -ref.force;
    EXPECT_LT(std::abs(f0.y()), 0.02 * ref.force) << where << ": Fy " << f0.y();
    // Newton's third law: the water exerts no net force on the pair
    EXPECT_LT((f0 + f1).norm(), 0.02 * ref.force)
        << where << ": F0 + F1 = " << (f0 + f1).transpose();
    // the two parts: suction Sm 2 R sin(alpha), tension 2 Ts sin(alpha + theta)
    EXPECT_LT(relErr(res.bodies[0].forceSuction.x(), ref.forceSuction), 0.02)
        << where << ": suction " << res.bodies[0].forceSuction.x() << " vs " << ref.forceSuction;
    EXPECT_LT(relErr(res.bodies[0].forceTension.x(), ref.forceTension), 0.02)
        << where << ": tension " << res.bodies[0].forceTension.x() << " vs " << ref.forceTension;
    EXPECT_LT((res.bodies[0].forceSuction + res.bodies[0].forceTension - f0).norm(),
              1e-9 * ref.force)
        << where;
    // the mirror symmetry about the line of centres leaves no torque about the centroid
    EXPECT_LT(std::abs(res.bodies[0].torque), 0.02 * ref.force * kR) << where;
  }
}

TEST(TwoDisks, TouchingBridgeAreaMatchesDiskGeometry) { checkArea({0.0, 0.0}, kTouchingRadii); }

TEST(TwoDisks, TouchingBridgeAreaMatchesDiskGeometryAtTwentyDegrees) {
  checkArea({0.0, 20 * kDeg}, kTouchingRadii);
}

TEST(TwoDisks, GapBridgeAreaMatchesDiskGeometry) { checkArea({0.1, 0.0}, kGapRadii); }

TEST(TwoDisks, GapBridgeAreaMatchesDiskGeometryAtTwentyDegrees) {
  checkArea({0.1, 20 * kDeg}, kGapRadii);
}

TEST(TwoDisks, TouchingBridgeForceIsSuctionPlusTension) { checkForce({0.0, 0.0}, kTouchingRadii); }

TEST(TwoDisks, TouchingBridgeForceIsSuctionPlusTensionAtTwentyDegrees) {
  checkForce({0.0, 20 * kDeg}, kTouchingRadii);
}

TEST(TwoDisks, GapBridgeForceIsSuctionPlusTension) { checkForce({0.1, 0.0}, kGapRadii); }

TEST(TwoDisks, GapBridgeForceIsSuctionPlusTensionAtTwentyDegrees) {
  checkForce({0.1, 20 * kDeg}, kGapRadii);
}

TEST(TwoDisks, WettedLengthAndContactLinesMatchHalfFillingAngle) {
  for (Real theta : {0.0, 20 * kDeg}) {
    const CapillarySolver solver = pairSolver({0.0, theta});
    for (Real rr : kTouchingRadii) {
      const Real r = rr * kR;
      const auto ref = diskPair(kR, 0, theta, r, kTs);
      const CapillaryResult res = solver.solveRadius(r);
      for (int i = 0; i < 2; ++i) {
        EXPECT_LT(relErr(res.bodies[i].wettedLength, ref.wettedLength), 0.01)
            << "theta " << theta / kDeg << " r/R " << rr << " body " << i;
        EXPECT_EQ(res.bodies[i].nContactLines, 2);
        EXPECT_NEAR(res.bodies[i].perimeter, 2 * kSides * kR * std::sin(kPi / kSides), 1e-12 * kR);
      }
      // chi = wetted / perimeter over the two grains
      EXPECT_LT(relErr(res.chi, ref.wettedLength / (2 * kPi * kR)), 0.01);
      // meniscus centres on the perpendicular bisector at height +-h
      ASSERT_EQ(res.menisci.size(), 2u);
      for (const auto& m : res.menisci) {
        EXPECT_NEAR(m.centre.x(), kR, 0.01 * kR);
        EXPECT_LT(relErr(std::abs(m.centre.y()), ref.h), 0.01) << "r/R " << rr;
        EXPECT_LT(relErr(std::abs(m.sweep), ref.sweep), 0.02) << "r/R " << rr;
      }
    }
  }
}

TEST(TwoDisks, PublishedForceOverestimatesTensionAlongLineOfCentres) {
  // Reference-only: the published 2 Ts (sin a / (sec a - 1) + 1) counts each contact line's
  // tension as if it pointed along the line of centres; the solver (tension tangent to the
  // meniscus) must agree with 2 Ts (sin a / (sec a - 1) + sin a) instead.
  const CapillarySolver solver = pairSolver({0.0, 0.0});
  const Real alpha = 30 * kDeg;
  const Real r = reference::touchingDisksRadius(kR, alpha);
  const Real f = solver.solveRadius(r).bodies[0].force.x();
  const Real ours = reference::touchingDisksForce(alpha, kTs);
  const Real published = reference::publishedTouchingDisksForce(alpha, kTs);
  EXPECT_LT(relErr(f, ours), 0.02);
  EXPECT_NEAR(published - ours, 2 * kTs * (1 - std::sin(alpha)), 1e-12);
  EXPECT_GT(relErr(f, published), 0.05);
}

TEST(TwoDisks, NoBridgeWhenMeniscusCannotSpanTheGap) {
  // gap 0.1 R: no circle of radius r < gap / 2 touches both disks
  const CapillarySolver solver = pairSolver({0.1, 0.0});
  const CapillaryResult res = solver.solveRadius(0.04 * kR);
  EXPECT_EQ(res.nMenisci, 0);
  EXPECT_EQ(res.waterArea, 0);
  EXPECT_EQ(res.bodies[0].force.norm(), 0);
  EXPECT_EQ(res.bodies[0].wettedLength, 0);
}

TEST(TwoDisks, NoBridgeForHydrophobicContact) {
  // theta > pi/2 on touching disks: every meniscus would be convex, so there is no bridge
  for (Real theta : {120 * kDeg, kPi}) {
    const CapillarySolver solver = pairSolver({0.0, theta});
    for (Real rr : {0.1, 1.0}) {
      const CapillaryResult res = solver.solveRadius(rr * kR);
      EXPECT_EQ(res.nMenisci, 0) << theta / kDeg << " deg";
      EXPECT_EQ(res.waterArea, 0) << theta / kDeg << " deg";
    }
  }
}

TEST(TwoDisks, SuctionAndRadiusSolvesAgree) {
  const CapillarySolver solver = pairSolver({0.0, 20 * kDeg});
  const Real r = 0.3 * kR;
  const CapillaryResult a = solver.solveRadius(r);
  const CapillaryResult b = solver.solveSuction(kTs / r);
  EXPECT_LT(relErr(b.radius, r), 1e-12);
  EXPECT_LT(relErr(b.waterArea, a.waterArea), 1e-9);
  EXPECT_LT((b.bodies[0].force - a.bodies[0].force).norm(), 1e-9 * a.bodies[0].force.norm());
  EXPECT_LT(relErr(solver.waterAreaAt(r), a.waterArea), 1e-9);
}

}  // namespace
}  // namespace capnmm
