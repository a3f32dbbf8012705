// SPDX-License-Identifier: MIT
// The pairwise pendular capillary law: the closed-form two-disk bridge against the independent
// reference of doc/derivations.md section 1 (tests/cpp/capillary/reference_geometry.hpp), its
// rupture gap, and the law in a scene: no bridge before the first contact, the bridge held up to
// the rupture gap (kept by the collider's reach and by checkpoints), equal and opposite loads on
// rigid bodies and on grain patches, bad input named.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "capillary/reference_geometry.hpp"
#include "contact/pendular_bridge.hpp"
#include "core/errors.hpp"
#include "scene/checkpoint.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

constexpr Real kTs = 0.07275;
constexpr Real kR = 1e-5;

using Pendular = Law2_VertexEdgeGeom_ContactPhys_PendularCapillary;

TEST(PendularBridge, EqualDisksMatchTheClosedFormReference) {
  for (Real d : {-0.02 * kR, 0.0, 0.05 * kR, 0.1 * kR})
    for (Real theta : {0.0, 20 * kPi / 180, 50 * kPi / 180})
      for (Real q : {0.05, 0.2, 0.5, 1.0, 3.0}) {
        const Real r = q * kR;
        const auto ref = reference::diskPair(kR, d, theta, r, kTs);
        const PendularBridgeForce b = pendularBridge(kR, kR, theta, theta, d, r, kTs);
        ASSERT_EQ(b.valid, ref.valid) << "d " << d << " theta " << theta << " r " << r;
        if (!ref.valid) continue;
        EXPECT_NEAR(b.force, ref.force, 1e-12 * ref.force);
        EXPECT_NEAR(b.filling1, ref.alpha, 1e-12);
        EXPECT_NEAR(b.filling2, ref.alpha, 1e-12);
        EXPECT_NEAR(b.height, ref.h, 1e-12 * ref.h);
      }
}

TEST(PendularBridge, TouchingDisksZeroAngleIsTwoTsRPlusRSinAlphaOverR) {
  // cos a = R / (R + r): F = 2 Ts (R + r) sin(a) / r (the neck cut, h = (R + r) sin a).
  for (Real q : {0.01, 0.1, 0.4142, 1.0, 10.0}) {
    const Real r = q * kR, a = std::acos(kR / (kR + r));
    const PendularBridgeForce b = pendularBridge(kR, kR, 0, 0, 0, r, kTs);
    ASSERT_TRUE(b.valid);
    EXPECT_NEAR(b.force, 2 * kTs * (kR + r) * std::sin(a) / r, 1e-12 * b.force);
    EXPECT_NEAR(b.force, reference::touchingDisksForce(a, kTs), 1e-12 * b.force);
  }
}

TEST(PendularBridge, UnequalDisksPullEachOtherEquallyAndSwapSymmetrically) {
  const Real R1 = kR, R2 = 2.5 * kR, t1 = 0.3, t2 = 0.9, r = 0.4 * kR, d = 0.05 * kR;
  const PendularBridgeForce b = pendularBridge(R1, R2, t1, t2, d, r, kTs);
  const PendularBridgeForce s = pendularBridge(R2, R1, t2, t1, d, r, kTs);
  ASSERT_TRUE(b.valid && s.valid);
  // Disk 2's own suction + tension equals disk 1's, and both the neck cut 2 Ts h / r.
  const Real f2 = kTs / r * 2 * R2 * std::sin(b.filling2) + 2 * kTs * std::sin(b.filling2 + t2);
  EXPECT_NEAR(f2, b.force, 1e-12 * b.force);
  EXPECT_NEAR(2 * kTs * b.height / r, b.force, 1e-12 * b.force);
  EXPECT_NEAR(s.force, b.force, 1e-12 * b.force);
  EXPECT_NEAR(s.filling1, b.filling2, 1e-12);
  // The meniscus centre is D_i from each centre: x1^2 + h^2 = D1^2, (L - x1)^2 + h^2 = D2^2.
  const Real L = R1 + R2 + d, D1 = std::sqrt(R1 * R1 + r * r + 2 * R1 * r * std::cos(t1));
  const Real D2 = std::sqrt(R2 * R2 + r * r + 2 * R2 * r * std::cos(t2));
  const Real x1 = std::sqrt(D1 * D1 - b.height * b.height);
  EXPECT_NEAR(std::hypot(L - x1, b.height), D2, 1e-12 * D2);
}

TEST(PendularBridge, RupturesWhereTheNeckPinches) {
  for (Real theta : {0.0, 0.4, 1.2})
    for (Real q : {0.05, 0.3, 2.0}) {
      const Real r = q * kR;
      const Real gap = pendularRuptureGap(kR, kR, theta, theta, r);
      // Independent: the reference's smallest radius with a positive neck at that gap is r.
      EXPECT_NEAR(reference::diskPairMinRadius(kR, gap, theta), r, 1e-12 * r);
      EXPECT_LT(gap, 2 * r * std::cos(theta));
      const PendularBridgeForce in = pendularBridge(kR, kR, theta, theta, gap * (1 - 1e-9), r, kTs);
      EXPECT_TRUE(in.valid);
      EXPECT_NEAR(in.height, r, 1e-6 * r);  // neck -> 0
      EXPECT_FALSE(pendularBridge(kR, kR, theta, theta, gap * (1 + 1e-9), r, kTs).valid);
    }
  EXPECT_FALSE(pendularBridge(kR, kR, kPi / 2, 0, 0, 0.3 * kR, kTs).valid);  // theta >= 90 deg
  EXPECT_FALSE(pendularBridge(kR, kR, 0, 2.0, 0, 0.3 * kR, kTs).valid);
}

// Two rigid 36-gons of circumradius kR on the x axis, vertex to vertex; body 0 fixed, body 1
// free; the engines without an integrator, so the test places body 1 itself.
struct PairScene {
  Scene scene;
  std::shared_ptr<InteractionLoop> loop = std::make_shared<InteractionLoop>();
  std::shared_ptr<Pendular> law = std::make_shared<Pendular>();
  Real r = 0.3 * kR;

  PairScene() {
    const GrainMat mat = testing::contactMat(1e9, 0.5);
    scene.addBody(Body::rigid(ConvexPolygon(reference::regularPolygon({-kR, 0}, kR, 36), "a"), 2650,
                              mat, kBlockAll));
    scene.addBody(
        Body::rigid(ConvexPolygon(reference::regularPolygon({kR, 0}, kR, 36), "b"), 2650, mat, 0));
    law->suction = kTs / r;
    loop->geom.reach = 0.01 * kR;
    loop->pendularLaw = law;
    scene.engines = {std::make_shared<ForceResetter>(), std::make_shared<AabbCollider>(), loop};
  }
  // Body 1 at `gap` from body 0 (vertex to vertex), then one step.
  void stepAt(Real gap) {
    scene.body(1).rigid().position = Vec2(kR + gap, 0);
    scene.body(1).updateBoundary();
    scene.step();
  }
  // The equivalent radius sqrt(area / pi) of the 36-gons.
  static Real equivalentRadius() { return std::sqrt(reference::regularPolygonArea(kR, 36) / kPi); }
};

TEST(PendularLaw, FormsOnContactAndHoldsUntilTheRuptureGap) {
  PairScene p;
  const Real Req = PairScene::equivalentRadius();
  const Real rupture = pendularRuptureGap(Req, Req, 0, 0, p.r);
  ASSERT_GT(rupture, 10 * p.loop->geom.reach);   // beyond the vertex-edge detection
  EXPECT_GE(p.loop->detectionReach(), rupture);  // but within the collider's reach
  p.stepAt(0.5 * rupture);  // never touched: no bridge although within the rupture gap
  EXPECT_EQ(p.law->bridges().size(), 0u);
  EXPECT_EQ(p.scene.body(1).rigid().force.norm(), 0);
  p.stepAt(0);  // touching: the bridge forms
  ASSERT_EQ(p.law->bridges().size(), 1u);
  for (Real f : {0.0, 0.5, 0.99}) {  // held while separating, the force of the closed form
    p.stepAt(f * rupture);
    ASSERT_EQ(p.law->bridges().size(), 1u) << f;
    const PendularBridge& b = p.law->bridges()[0];
    const auto ref = reference::diskPair(Req, f * rupture, 0, p.r, kTs);
    EXPECT_NEAR(b.gap, f * rupture, 1e-9 * kR);
    EXPECT_NEAR(b.radius1, Req, 1e-12 * Req);
    EXPECT_NEAR(b.force, ref.force, 1e-7 * ref.force) << f;
    EXPECT_NEAR(b.ruptureGap, rupture, 1e-12 * kR);
    // Body 1 is pulled towards body 0 (-x), body 0 the other way, exactly opposite.
    const RigidState& s0 = p.scene.body(0).rigid();
    const RigidState& s1 = p.scene.body(1).rigid();
    EXPECT_NEAR(s1.force.x(), -ref.force, 1e-7 * ref.force);
    EXPECT_EQ((s0.force + s1.force).norm(), 0);
    EXPECT_LT(std::abs(s0.torque) + std::abs(s1.torque), 1e-12 * ref.force * kR);
    EXPECT_NEAR(b.point1.x(), 0, 1e-12 * kR);  // the facing vertices
    EXPECT_NEAR(b.point2.x(), f * rupture, 1e-12 * kR);
  }
  p.stepAt(1.01 * rupture);  // past the rupture gap: broken
  EXPECT_EQ(p.law->bridges().size(), 0u);
  p.stepAt(0.5 * rupture);  // and it does not form again before the next contact
  EXPECT_EQ(p.law->bridges().size(), 0u);
  EXPECT_EQ(p.scene.body(1).rigid().force.norm(), 0);
}

TEST(PendularLaw, TouchingContactsStillGetThePenaltyForce) {
  PairScene p;
  p.stepAt(-1e-3 * kR);  // overlap: penalty contact plus bridge
  ASSERT_EQ(p.law->bridges().size(), 1u);
  ASSERT_FALSE(p.scene.interactions.forces.empty());
  Real penalty = 0;  // x-force of the penalty contacts on body 1
  for (std::size_t k = 0; k < p.scene.interactions.forces.size(); ++k) {
    const auto& g = p.scene.interactions.geoms[k];
    const auto& f = p.scene.interactions.forces[k];
    penalty += (g.vertexBody == 1 ? f.forceOnVertexBody : f.forceOnEdgeBody).x();
  }
  EXPECT_GT(penalty, 0);                              // repulsion
  EXPECT_GT(p.loop->penaltyLaw().historySize(), 0u);  // the pendular law's own penalty law
  EXPECT_NEAR(p.scene.body(1).rigid().force.x(), penalty - p.law->bridges()[0].force,
              1e-12 * penalty);
}

TEST(PendularLaw, GrainPatchesTakeEqualAndOppositeLoads) {
  Scene scene;
  const GrainMat mat = testing::contactMat(1e9, 0.5);
  for (Real x : {-kR, kR})
    scene.addBody(Body::deformable(ConvexPolygon(reference::regularPolygon({x, 0}, kR, 36), "g"),
                                   ElasticMaterial(1e9, 0.3, 2650), mat, 0.5 * kR));
  scene.body(1).contactAngle = 0.3;
  auto law = std::make_shared<Pendular>();
  law->suction = kTs / (0.2 * kR);
  auto loop = std::make_shared<InteractionLoop>();
  loop->pendularLaw = law;
  scene.engines = {std::make_shared<ForceResetter>(), std::make_shared<AabbCollider>(), loop};
  scene.step();
  ASSERT_EQ(law->bridges().size(), 1u);
  const Real Req = PairScene::equivalentRadius(), F = law->bridges()[0].force;
  EXPECT_NEAR(F, pendularBridge(Req, Req, 0, 0.3, 0, 0.2 * kR, kTs).force, 1e-9 * F);
  Vec2 sum[2];
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd& f = scene.body(i).grain().state.externalForce;
    sum[i] = Vec2(0, 0);
    for (Eigen::Index k = 0; k < f.size(); k += 2) sum[i] += Vec2(f[k], f[k + 1]);
  }
  EXPECT_NEAR(sum[0].x(), F, 1e-12 * F);  // the weights add up to one
  EXPECT_LT((sum[0] + sum[1]).norm(), 1e-12 * F);
}

TEST(PendularLaw, BridgeHistorySurvivesACheckpoint) {
  const auto path = std::filesystem::temp_directory_path() / "capnmm_pendular_checkpoint.json";
  PairScene p;
  const Real rupture =
      pendularRuptureGap(PairScene::equivalentRadius(), PairScene::equivalentRadius(), 0, 0, p.r);
  p.stepAt(0);
  p.stepAt(0.5 * rupture);
  ASSERT_EQ(p.law->bridges().size(), 1u);
  saveCheckpoint(p.scene, path.string());
  PairScene q;  // a fresh scene that never touched
  loadCheckpoint(q.scene, path.string());
  q.stepAt(0.5 * rupture);
  EXPECT_EQ(q.law->bridges().size(), 1u);
  // A checkpoint with bridges does not load into a loop without the pendular law.
  PairScene plain;
  plain.loop->pendularLaw.reset();
  EXPECT_THROW(loadCheckpoint(plain.scene, path.string()), InputError);
  std::filesystem::remove(path);
}

TEST(PendularLaw, BadInputIsNamed) {
  PairScene p;
  for (Real s : {0.0, -1.0, std::nan(""), std::numeric_limits<Real>::infinity()}) {
    p.law->suction = s;
    try {
      p.scene.step();
      ADD_FAILURE() << "suction " << s << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("suction"), std::string::npos) << e.what();
    }
  }
  p.law->suction = 1000;
  p.law->surfaceTension = 0;
  EXPECT_THROW(p.law->validate(), InputError);
}

}  // namespace
}  // namespace capnmm
