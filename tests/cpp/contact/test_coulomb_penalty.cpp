// SPDX-License-Identifier: MIT
// test_coulomb_penalty.cpp: the penalty Coulomb law: Fn = kn delta, Newton's third law (forces
// and torques), locked -> sliding exactly at |Fs| = c l + Fn tan(phi), sliding on the cone with
// slip work = sum |Fs| |d slip|, opening clears the history, bad phys names the field.
#include <gtest/gtest.h>

#include <string>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "contact_fixtures.hpp"
#include "core/errors.hpp"

namespace capnmm {
namespace {

using namespace contact_test;
using Law = Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty;

// A hand-built contact on the x axis (normal +y) at depth `depth`, tangential position xi.
VertexEdgeGeom flatContact(Real depth, Real xi) {
  VertexEdgeGeom g;
  g.vertexBody = 1, g.edgeBody = 0;
  g.normal = Vec2(0, 1), g.tangent = Vec2(1, 0);
  g.gap = -depth, g.tangentialPosition = xi, g.edgeLength = 10, g.t = xi / 10;
  g.vertex = Vec2(xi, -depth), g.point = Vec2(xi, -depth / 2);
  return g;
}

ContactPhys phys(Real kn, Real ks, Real tanPhi, Real c) { return {kn, ks, tanPhi, c}; }

TEST(CoulombPenalty, NormalForceIsKnDelta) {
  const Real delta = 2e-3, kn = 1e10;
  const auto geoms = Ig2_Polygon_Polygon_VertexEdgeGeom{}(rectangle(0, 0, 1, 1), 0,
                                                          rectangle(0.2, 1 - delta, 1, 1), 1);
  Law law;
  const auto f = law.applyAll(geoms, phys(kn, 0.5 * kn, 0.5, 0));
  ASSERT_EQ(f.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(f[k].state, ContactState::Locked);
    EXPECT_NEAR(f[k].normalForce, kn * delta, 1e-9 * kn * delta);
    EXPECT_NEAR((f[k].forceOnVertexBody - kn * delta * geoms[k].normal).norm(), 0,
                1e-9 * kn * delta);
  }
  // The upper square is pushed up: net +y force of 2 kn delta.
  const Vec2 onUpper = f[0].forceOnEdgeBody + f[1].forceOnVertexBody;
  EXPECT_NEAR(onUpper.y(), 2 * kn * delta, 1e-9 * kn * delta);
  EXPECT_NEAR(onUpper.x(), 0, 1e-9 * kn * delta);
}

// Two rotated squares overlapping at a slant, the upper one moved tangentially for a few steps:
// the forces on the two bodies cancel and so do their torques about any point.
TEST(CoulombPenalty, NewtonThirdLawForcesAndTorques) {
  const Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  Law law;
  const ContactPhys p = phys(1e9, 4e8, 0.4, 1e4);
  const auto a = moved(rectangle(-0.5, -0.5, 1, 1), 0.17, Vec2(0, 0));
  int contacts = 0;
  Real maxShear = 0;
  for (int step = 0; step < 6; ++step) {
    const auto b = moved(rectangle(-0.5, -0.5, 1, 1), -0.35, Vec2(0.3 + 2e-4 * step, 0.97));
    const auto geoms = ig(a, 0, b, 1);
    ASSERT_FALSE(geoms.empty());
    const auto f = law.applyAll(geoms, p);
    Vec2 force[2] = {Vec2::Zero(), Vec2::Zero()};
    Real torque[2] = {0, 0};
    const Vec2 o(-3.1, 4.7);
    Real scale = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int vb = geoms[k].vertexBody, eb = geoms[k].edgeBody;
      force[vb] += f[k].forceOnVertexBody, force[eb] += f[k].forceOnEdgeBody;
      torque[vb] += cross(f[k].point - o, f[k].forceOnVertexBody);
      torque[eb] += cross(f[k].point - o, f[k].forceOnEdgeBody);
      scale = std::max(scale, f[k].forceOnVertexBody.norm());
      contacts += f[k].state != ContactState::Open;
      maxShear = std::max(maxShear, std::abs(f[k].shearForce));
    }
    EXPECT_GT(scale, 0);
    EXPECT_LE((force[0] + force[1]).norm(), 1e-14 * scale);
    // Lever arms are below 10 m: round-off bound 1e-14 * 10 m * force.
    EXPECT_LE(std::abs(torque[0] + torque[1]), 1e-13 * scale);
  }
  EXPECT_GT(contacts, 0);
  EXPECT_GT(maxShear, 0);
}

// kn = 1000, depth 1: Fn = 1000; tan(phi) = 0.5; ks = 100; steps of 0.5 m (binary-exact).
TEST(CoulombPenalty, LockedToSlidingExactlyAtTheLimit) {
  const ContactPhys p = phys(1000, 100, 0.5, 0);
  Law law;
  EXPECT_EQ(law.apply(flatContact(1, 0), p).shearForce, 0);  // a new contact: no shear yet
  for (int k = 1; k <= 10; ++k) {
    const ContactForce f = law.apply(flatContact(1, 0.5 * k), p);
    EXPECT_EQ(f.state, ContactState::Locked) << k;
    EXPECT_EQ(f.shearForce, -50.0 * k);
    EXPECT_EQ(f.slipIncrement, 0);
  }  // |Fs| = 500 = Fn tan(phi): still locked
  const ContactForce f = law.apply(flatContact(1, 5 + 1e-9), p);
  EXPECT_EQ(f.state, ContactState::Sliding);
  EXPECT_EQ(f.shearForce, -500);
  EXPECT_NEAR(f.slipIncrement, 1e-9, 1e-15);

  // Cohesion c = 12.5 Pa on length 2 m adds 25 N/m: limit 525, reached in one step of 5.25 m.
  const ContactPhys pc = phys(1000, 100, 0.5, 12.5);
  VertexEdgeGeom g = flatContact(1, 0);
  g.length = 2;
  Law cohesive;
  cohesive.apply(g, pc);
  g.tangentialPosition = 5.25;
  EXPECT_EQ(cohesive.apply(g, pc).state, ContactState::Locked);
  EXPECT_EQ(cohesive.history(ContactKey::of(g))->shearForce, -525);
  g.tangentialPosition = 5.25 + 1e-9;
  const ContactForce s = cohesive.apply(g, pc);
  EXPECT_EQ(s.state, ContactState::Sliding);
  EXPECT_EQ(s.shearForce, -525);
}

// Past the limit, with the depth varying: Fs follows the cone, slip is the excess motion, the
// slip work is sum |Fs| |d slip|; reversing the motion locks the contact again.
TEST(CoulombPenalty, SlidingStaysOnTheConeAndAccumulatesSlipWork) {
  const ContactPhys p = phys(1000, 100, 0.5, 0);
  Law law;
  law.apply(flatContact(1, 0), p);
  law.apply(flatContact(1, 6), p);  // trial 600 > 500: slip 1
  Real xi = 6, slip = 1, work = 500 * 1;
  for (int k = 0; k < 20; ++k) {
    const Real depth = 1 + 0.01 * (k % 7), dxi = 0.1 + 0.05 * (k % 3);
    xi += dxi;
    const ContactForce f = law.apply(flatContact(depth, xi), p);
    const Real limit = 1000 * depth * 0.5;
    ASSERT_EQ(f.state, ContactState::Sliding) << k;
    EXPECT_NEAR(f.shearForce, -limit, 1e-12 * limit);
    // |trial| = previous limit + ks dxi; the excess over this step's limit is slip.
    const Real previous = k == 0 ? 500 : 1000 * (1 + 0.01 * ((k - 1) % 7)) * 0.5;
    const Real dslip = (previous + 100 * dxi - limit) / 100;
    EXPECT_NEAR(f.slipIncrement, dslip, 1e-12);
    slip += dslip, work += limit * dslip;
  }
  const ShearHistory* h = law.history(ContactKey::of(flatContact(1, 0)));
  ASSERT_NE(h, nullptr);
  EXPECT_NEAR(h->slip, slip, 1e-12 * slip);
  EXPECT_NEAR(h->slipWork, work, 1e-12 * work);
  EXPECT_NEAR(law.totalSlipWork(), work, 1e-12 * work);
  const Real lastDepth = 1 + 0.01 * (19 % 7);
  const ContactForce back = law.apply(flatContact(lastDepth, xi - 1), p);
  EXPECT_EQ(back.state, ContactState::Locked);
  EXPECT_NEAR(back.shearForce, -1000 * lastDepth * 0.5 + 100, 1e-9);
}

TEST(CoulombPenalty, UnloadingOpensAndClearsHistory) {
  const ContactPhys p = phys(1000, 100, 0.5, 0);
  Law law;
  law.apply(flatContact(1, 0), p);
  law.apply(flatContact(1, 2), p);
  ASSERT_EQ(law.historySize(), 1u);
  const ContactForce open = law.apply(flatContact(-1e-9, 3), p);  // gap > 0
  EXPECT_EQ(open.state, ContactState::Open);
  EXPECT_EQ(open.normalForce, 0);
  EXPECT_EQ(open.shearForce, 0);
  EXPECT_EQ(open.forceOnVertexBody.norm(), 0);
  EXPECT_EQ(law.historySize(), 0u);
  EXPECT_EQ(law.apply(flatContact(0, 3), p).state, ContactState::Open);  // w = 0 is open
  // Re-closing starts a fresh spring: no shear on the first step.
  const ContactForce again = law.apply(flatContact(1, 4), p);
  EXPECT_EQ(again.state, ContactState::Locked);
  EXPECT_EQ(again.shearForce, 0);
  // applyAll forgets contacts that are no longer detected.
  law.applyAll({}, p);
  EXPECT_EQ(law.historySize(), 0u);
  EXPECT_THROW(law.applyAll({flatContact(1, 0)}, std::vector<ContactPhys>{}), InputError);
}

TEST(CoulombPenalty, BadPhysNamesTheField) {
  const std::vector<std::pair<ContactPhys, std::string>> cases = {
      {phys(0, 1, 0.5, 0), "kn"},
      {phys(1, -1, 0.5, 0), "ks"},
      {phys(1, 1, -0.5, 0), "tan_friction"},
      {phys(1, 1, 0.5, -2), "cohesion"}};
  for (const auto& [p, field] : cases) {
    Law law;
    try {
      law.apply(flatContact(1, 0), p);
      ADD_FAILURE() << "no InputError for " << field;
    } catch (const InputError& err) {
      EXPECT_EQ(std::string(err.what()).rfind(field + ":", 0), 0u) << err.what();
    }
  }
}

}  // namespace
}  // namespace capnmm
