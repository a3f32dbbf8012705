// SPDX-License-Identifier: MIT
// test_three_disks.cpp: three touching disks (720-gons, vertex at angle 0, centres on an
// equilateral triangle of side 2R): the central pore stays pendular below its inscribed radius
// r_c = R (2/sqrt3 - 1) and fills completely above it (doc/derivations.md §5).
//
// Polygon effect: the contact directions (0, 60, 120 deg) and the pore-centre directions (30, 90,
// 150 deg) are multiples of 0.5 deg, so the 720-gons touch vertex to vertex and the 720-gon
// pore's inscribed radius equals the disks' r_c exactly. The pendular water is compared with the
// exact 720-gon wedge (reference::polygonPairWedge, which differs from the disk A_m by < 5e-4).
// Near r_c (within about 1 %) the menisci of the 720-gons reach the shared vertex at 30 deg
// before the disks' would; the radii below stay clear of that.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace capnmm {
namespace {

using reference::polygonPairWedge;
using scene::relErr;

constexpr Real kR = 1e-5;
constexpr int kSides = 720;
constexpr Real kTs = 0.07275;

Ring centreTriangle() {
  const auto c = scene::triangleCentres(kR);
  return {c[0], c[1], c[2]};
}

CapillarySolver triangleSolver(bool inPore) {
  CapillaryOptions o;
  o.surfaceTension = kTs;
  if (inPore) o.domain = centreTriangle();
  return CapillarySolver(scene::triangleCluster(kR, kSides, 0.0), o);
}

TEST(ThreeDisks, InscribedRadiusIsWhereTheMenisciMeet) {
  // reference-only: alpha = 30 deg gives r = R (sec 30 - 1) = R (2/sqrt3 - 1) and a meniscus
  // centre R tan 30 = R/sqrt3 from the contact, i.e. at the pore centre
  const Real rc = reference::threeDisksCriticalRadius(kR);
  EXPECT_NEAR(reference::touchingDisksRadius(kR, kPi / 6), rc, 1e-15);
  EXPECT_NEAR(reference::diskPair(kR, 0, 0, rc).h, kR / std::sqrt(3.0), 1e-15);
}

TEST(ThreeDisks, CentralPoreIsNotFullBelowInscribedRadius) {
  const Real rc = reference::threeDisksCriticalRadius(kR);
  const CapillarySolver pore = triangleSolver(true);
  const CapillarySolver all = triangleSolver(false);
  const Real poreArea = reference::threePolygonsPoreArea(kR, kSides);
  ASSERT_TRUE(pore.poreArea().has_value());
  EXPECT_LT(relErr(*pore.poreArea(), poreArea), 1e-9);
  for (Real f : {0.5, 0.8}) {
    const Real r = f * rc;
    const Real wedge = polygonPairWedge(kR, kSides, 0.0, r, kTs).area;
    const CapillaryResult in = pore.solveRadius(r);
    EXPECT_LT(relErr(in.waterArea, 3 * wedge), 0.01) << "r/rc = " << f;
    EXPECT_LT(in.waterArea, 0.9 * poreArea) << "r/rc = " << f;
    ASSERT_TRUE(in.saturation.has_value());
    EXPECT_LT(*in.saturation, 0.9);
    const CapillaryResult tot = all.solveRadius(r);
    EXPECT_LT(relErr(tot.waterArea, 6 * wedge), 0.01) << "r/rc = " << f;
    EXPECT_EQ(tot.nMenisci, 6) << "r/rc = " << f;
  }
}

TEST(ThreeDisks, CentralPoreIsFullAboveInscribedRadius) {
  const Real rc = reference::threeDisksCriticalRadius(kR);
  const CapillarySolver pore = triangleSolver(true);
  const CapillarySolver all = triangleSolver(false);
  const Real poreArea = reference::threePolygonsPoreArea(kR, kSides);
  for (Real f : {1.01, 1.2, 2.0}) {
    const Real r = f * rc;
    const CapillaryResult in = pore.solveRadius(r);
    EXPECT_LT(relErr(in.waterArea, poreArea), 1e-3) << "r/rc = " << f;
    ASSERT_TRUE(in.saturation.has_value());
    EXPECT_NEAR(*in.saturation, 1.0, 1e-3);
    const CapillaryResult tot = all.solveRadius(r);
    const Real outer = 3 * polygonPairWedge(kR, kSides, 0.0, r, kTs).area;
    EXPECT_LT(relErr(tot.waterArea, poreArea + outer), 0.01) << "r/rc = " << f;
    EXPECT_EQ(tot.nMenisci, 3) << "r/rc = " << f;  // the three inner menisci fused away
  }
}

}  // namespace
}  // namespace capnmm
