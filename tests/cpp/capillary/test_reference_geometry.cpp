// SPDX-License-Identifier: MIT
// test_reference_geometry.cpp: the C++ references agree with their numpy twin
// (tests/python/reference_geometry.py, itself checked against brute-force integration by
// tests/python/test_reference_geometry.py) and with the identities of doc/derivations.md.
// Values below were printed by the Python twin (R = 1, Ts = 0.07275).
#include <gtest/gtest.h>

#include "reference_geometry.hpp"

namespace capnmm {
namespace {

namespace ref = reference;
constexpr Real kDeg = kPi / 180;

TEST(ReferenceGeometry, DiskPairAgreesWithPythonTwin) {
  struct Row {
    Real d, theta, r, area, force, alpha, h;
  };
  const Row rows[] = {
      {0.0, 0.0, 0.2, 0.03823498328041912, 0.4825689069967106, 0.585685543457151,
       0.6633249580710799},
      {0.1, 20 * kDeg, 0.3, 0.07964072569442751, 0.3601155447000576, 0.5356363517042974,
       0.7425062777320776},
      {0.0, 20 * kDeg, 2.0, 0.19313054159496568, 0.2026419939331255, 0.9928785908501168,
       2.785456961280076},
  };
  for (const Row& w : rows) {
    const auto b = ref::diskPair(1.0, w.d, w.theta, w.r);
    EXPECT_NEAR(b.areaMeniscus, w.area, 1e-12 * w.area);
    EXPECT_NEAR(b.force, w.force, 1e-12 * w.force);
    EXPECT_NEAR(b.alpha, w.alpha, 1e-12);
    EXPECT_NEAR(b.h, w.h, 1e-12);
  }
}

TEST(ReferenceGeometry, PolygonWedgeAgreesWithPythonTwin) {
  struct Row {
    int n;
    Real gap, r, area, y0;
  };
  const Row rows[] = {{36, 0.0, 0.2, 0.0391373384396604, 0.6573538065848858},
                      {36, 0.0, 0.03, 0.0039574808558188665, 0.23286103918204376},
                      {720, 0.1, 0.3, 0.089623107520395, 0.7664742956489037}};
  for (const Row& w : rows) {
    const auto p = ref::polygonPairWedge(1.0, w.n, w.gap, w.r);
    EXPECT_NEAR(p.area, w.area, 1e-10 * w.area) << w.n << " " << w.r;
    EXPECT_NEAR(p.y0, w.y0, 1e-10) << w.n << " " << w.r;
  }
}

TEST(ReferenceGeometry, TouchingDisksMatchPublishedAreaAndRadius) {
  for (Real deg : {5.0, 20.0, 45.0, 70.0}) {
    const Real a = deg * kDeg;
    const Real r = ref::touchingDisksRadius(1.0, a);
    const auto b = ref::diskPair(1.0, 0, 0, r);
    EXPECT_NEAR(b.alpha, a, 1e-12);
    EXPECT_NEAR(b.areaMeniscus, ref::touchingDisksMeniscusArea(1.0, a), 1e-12);
    EXPECT_NEAR(b.force, ref::touchingDisksForce(a), 1e-12);
    EXPECT_NEAR(ref::publishedTouchingDisksForce(a) - b.force, 2 * 0.07275 * (1 - std::sin(a)),
                1e-12);
  }
}

TEST(ReferenceGeometry, DiskPairForceEqualsNeckCut) {
  // integrating suction + tension over one disk equals the free body cut through the neck
  for (Real theta : {0.0, 20 * kDeg, 50 * kDeg})
    for (Real r : {0.3, 1.0, 4.0}) {
      const auto b = ref::diskPair(1.0, 0.2, theta, r);
      ASSERT_TRUE(b.valid);
      EXPECT_NEAR(b.force, 0.07275 / r * 2 * b.neck + 2 * 0.07275, 1e-12);
      EXPECT_NEAR(b.force, 2 * 0.07275 * b.h / r, 1e-12);
    }
}

TEST(ReferenceGeometry, DiskPairBridgeNeedsPositiveNeck) {
  const Real rmin = ref::diskPairMinRadius(1.0, 0.1, 20 * kDeg);
  EXPECT_TRUE(ref::diskPair(1.0, 0.1, 20 * kDeg, 1.001 * rmin).valid);
  EXPECT_FALSE(ref::diskPair(1.0, 0.1, 20 * kDeg, 0.999 * rmin).valid);
  EXPECT_EQ(ref::diskPairMinRadius(1.0, 0.0, 0.0), 0.0);
}

TEST(ReferenceGeometry, PlatesAgreeWithPythonTwin) {
  EXPECT_NEAR(ref::platesBridgeArea(1.0, 20 * kDeg, 40 * kDeg, 3.0), 2.000462666927006, 1e-12);
  EXPECT_NEAR(ref::platesRadius(1.0, 0, 0), 0.5, 1e-15);
  EXPECT_NEAR(ref::platesPinnedArea(1.0, 10.0, 0.5), 10 - kPi / 4, 1e-12);
}

TEST(ReferenceGeometry, PublishedSaturationIsHalfTheCentralPoreValue) {
  for (Real deg : {10.0, 30.0, 44.0}) {
    const Real a = deg * kDeg;
    EXPECT_NEAR(ref::fourDisksSaturationPublished(a), 0.5 * ref::fourDisksSaturationCentralPore(a),
                1e-14);
  }
  EXPECT_NEAR(ref::fourDisksCriticalRadius(1.0), ref::touchingDisksRadius(1.0, kPi / 4), 1e-14);
  EXPECT_NEAR(ref::fourPolygonsPoreArea(1.0, 100000), ref::fourDisksPoreArea(1.0), 1e-8);
  EXPECT_NEAR(ref::threePolygonsPoreArea(1.0, 720), ref::threeDisksPoreArea(1.0), 1e-4);
}

}  // namespace
}  // namespace capnmm
