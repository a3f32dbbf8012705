// SPDX-License-Identifier: MIT
// test_four_disk_cluster.cpp: the published ideal contact-disk model (Case 1): four touching
// regular 36-gons (vertices on circles of radius R = 1e-5 m, vertex at angle 0) in a 2x2 square,
// theta = 0, against the exact 36-gon geometry of doc/derivations.md §3-§4.
//
// Polygon vs disk: over the radii tested here the 36-gon holds more water than the disk at the
// same r (the two touch vertex to vertex in a 10-degree wedge; below r = 0.0068 R the wedge
// holds less than the disk's cusp): per meniscus
// +25 % at r = 0.01 R, +9 % at 0.03 R, +9 % at 0.15 R, +2.3 % at 0.25 R, +4.5 % at 0.33 R,
// +1.1 % at 0.40 R (reference::polygonPairWedge vs reference::touchingDisksMeniscusArea). The
// disk formula therefore holds nowhere in the pendular range to 1 %, and only the exact 36-gon
// geometry is asserted; the disk formula is printed for information. The 36-gon pore's
// inscribed radius is R (sqrt 2 - cos 5 deg) = 0.41802 R (disks: 0.41421 R).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/errors.hpp"
#include "scenes.hpp"

namespace capnmm {
namespace {

using reference::polygonPairWedge;
using scene::relErr;

constexpr Real kR = 1e-5;
constexpr int kSides = 36;
constexpr Real kTs = 0.07275;
const std::vector<Real> kPendularRadii = {0.03, 0.08, 0.15, 0.25, 0.33, 0.40};  // r / R

CapillarySolver clusterSolver(std::optional<Ring> domain = {}) {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  o.domain = std::move(domain);
  return CapillarySolver(scene::squareCluster(kR, kSides, 0.0), o);
}

TEST(FourDiskCluster, InscribedRadiusBoundsThePendularRange) {
  // reference-only: at r_c = R (sqrt 2 - 1) the four disk menisci meet (alpha = 45 deg) and
  // coincide with the pore's inscribed circle; the 36-gon's pore admits a slightly larger disk
  EXPECT_NEAR(reference::touchingDisksRadius(kR, kPi / 4), reference::fourDisksCriticalRadius(kR),
              1e-15);
  EXPECT_NEAR(reference::fourPolygonsPoreInscribedRadius(kR, kSides),
              kR * (std::sqrt(2.0) - std::cos(kPi / 36)), 1e-15);
  EXPECT_GT(reference::fourPolygonsPoreInscribedRadius(kR, kSides), 0.40 * kR);
}

TEST(FourDiskCluster, PendularWaterAreaMatchesExact36GonGeometry) {
  const CapillarySolver solver = clusterSolver();
  for (Real rr : kPendularRadii) {
    const Real r = rr * kR;
    const auto wedge = polygonPairWedge(kR, kSides, 0.0, r, kTs);
    ASSERT_TRUE(wedge.valid);
    const Real exact = 8 * wedge.area;
    const Real disk = 8 * reference::diskPair(kR, 0, 0, r).areaMeniscus;
    const CapillaryResult res = solver.solveRadius(r);
    std::printf("  r/R = %.2f: solver %.6e, exact 36-gon %.6e (%+.3f %%), disks %.6e\n", rr,
                res.waterArea, exact, 100 * (res.waterArea / exact - 1), disk);
    EXPECT_LT(relErr(res.waterArea, exact), 0.005)
        << "r/R = " << rr << ": " << res.waterArea << " vs exact 36-gon " << exact;
    EXPECT_EQ(res.nMenisci, 8) << "r/R = " << rr;
  }
}

TEST(FourDiskCluster, ForcesOnEachGrainMatchTwoWedgeBridges) {
  // each grain has two bridges, along +-x and +-y towards its neighbours, each 2 Ts y0 / r
  const CapillarySolver solver = clusterSolver();
  for (Real rr : {0.08, 0.25}) {
    const Real r = rr * kR;
    const auto wedge = polygonPairWedge(kR, kSides, 0.0, r, kTs);
    const CapillaryResult res = solver.solveRadius(r);
    ASSERT_EQ(res.bodies.size(), 4u);
    Vec2 sum(0, 0);
    const Vec2 centres[4] = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)};
    for (int i = 0; i < 4; ++i) {
      // pulled towards the cluster centre along both axes
      const Vec2 expected = -wedge.force * centres[i];
      EXPECT_LT((res.bodies[i].force - expected).norm(), 0.02 * expected.norm())
          << "r/R = " << rr << " grain " << i << ": " << res.bodies[i].force.transpose() << " vs "
          << expected.transpose();
      sum += res.bodies[i].force;
    }
    EXPECT_LT(sum.norm(), 0.02 * wedge.force) << "r/R = " << rr;
  }
}

TEST(FourDiskCluster, CentralPoreSaturationMatchesExactGeometry) {
  // domain = the square of the centres: the water there is the 4 inner wedges, the pore the
  // central pore 4R^2 - A(36-gon); Sr = 4 w / pore (the disk analogue is 4 A_m / ((4 - pi) R^2))
  const CapillarySolver solver = clusterSolver(scene::squareRing(-kR, -kR, kR, kR));
  const Real pore = reference::fourPolygonsPoreArea(kR, kSides);
  ASSERT_TRUE(solver.poreArea().has_value());
  EXPECT_LT(relErr(*solver.poreArea(), pore), 1e-9);
  for (Real rr : {0.08, 0.25, 0.40}) {
    const Real r = rr * kR;
    const Real inner = 4 * polygonPairWedge(kR, kSides, 0.0, r, kTs).area;
    const CapillaryResult res = solver.solveRadius(r);
    EXPECT_LT(relErr(res.waterArea, inner), 0.005) << "r/R = " << rr;
    ASSERT_TRUE(res.saturation.has_value());
    EXPECT_LT(relErr(*res.saturation, inner / pore), 0.005) << "r/R = " << rr;
  }
}

TEST(FourDiskCluster, BoundingSquareSaturationIsHalfTheCentralPoreValue) {
  // domain = the 4R x 4R bounding square: all 8 wedges over 16R^2 - 4 A(36-gon) = 4 x the
  // central pore; this is the reference area behind the published Sr = 2/(4 - pi)[...]
  const CapillarySolver inner = clusterSolver(scene::squareRing(-kR, -kR, kR, kR));
  const CapillarySolver outer = clusterSolver(scene::squareRing(-2 * kR, -2 * kR, 2 * kR, 2 * kR));
  const Real pore = 16 * kR * kR - 4 * reference::regularPolygonArea(kR, kSides);
  ASSERT_TRUE(outer.poreArea().has_value());
  EXPECT_LT(relErr(*outer.poreArea(), pore), 1e-9);
  for (Real rr : {0.08, 0.25}) {
    const Real r = rr * kR;
    const Real all = 8 * polygonPairWedge(kR, kSides, 0.0, r, kTs).area;
    const CapillaryResult a = outer.solveRadius(r);
    const CapillaryResult b = inner.solveRadius(r);
    EXPECT_LT(relErr(a.waterArea, all), 0.005) << "r/R = " << rr;
    ASSERT_TRUE(a.saturation.has_value() && b.saturation.has_value());
    EXPECT_LT(relErr(*a.saturation, all / pore), 0.005) << "r/R = " << rr;
    EXPECT_LT(relErr(*a.saturation, 0.5 * *b.saturation), 0.005) << "r/R = " << rr;
  }
}

TEST(FourDiskCluster, CentralPoreFillsAboveInscribedRadius) {
  // r = 0.5 R > 0.41802 R: no air disk fits in the central pore; it is full, its four menisci
  // are gone, and the four outer wedges remain
  const CapillarySolver solver = clusterSolver();
  const Real r = 0.5 * kR;
  const Real expected =
      reference::fourPolygonsPoreArea(kR, kSides) + 4 * polygonPairWedge(kR, kSides, 0.0, r).area;
  const CapillaryResult res = solver.solveRadius(r);
  EXPECT_LT(relErr(res.waterArea, expected), 0.005) << res.waterArea << " vs " << expected;
  EXPECT_EQ(res.nMenisci, 4);
}

TEST(FourDiskCluster, SaturationWithoutDomainCountsOnlyTheEnclosedPore) {
  // No domain: the pore space is the void the grains enclose (the central pore); the outer
  // wedges count in the water area but not in Sr, which stays <= 1
  const CapillarySolver solver = clusterSolver();
  const Real pore = reference::fourPolygonsPoreArea(kR, kSides);
  ASSERT_TRUE(solver.poreArea().has_value());
  EXPECT_LT(relErr(*solver.poreArea(), pore), 1e-9);
  const Real r = 0.25 * kR;
  const Real wedge = polygonPairWedge(kR, kSides, 0.0, r, kTs).area;
  const CapillaryResult pendular = solver.solveRadius(r);
  EXPECT_LT(relErr(pendular.waterArea, 8 * wedge), 0.005);
  EXPECT_LT(relErr(*pendular.saturation, 4 * wedge / pore), 0.005);
  const CapillaryResult full = solver.solveRadius(0.5 * kR);
  EXPECT_NEAR(*full.saturation, 1.0, 1e-6);
  // a volume target above the enclosed pore area is reachable: the outer wedges hold the rest
  const CapillaryResult res = solver.solveWaterArea(full.waterArea);
  EXPECT_LT(relErr(res.waterArea, full.waterArea), 1e-6);
}

TEST(FourDiskCluster, TargetAboveTheDomainPoreAreaIsAnError) {
  const CapillarySolver solver = clusterSolver(scene::squareRing(-kR, -kR, kR, kR));
  const Real pore = reference::fourPolygonsPoreArea(kR, kSides);
  EXPECT_THROW(solver.solveWaterArea(1.01 * pore), InputError);
}

}  // namespace
}  // namespace capnmm
