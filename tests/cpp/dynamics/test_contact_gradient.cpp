// SPDX-License-Identifier: MIT
// test_contact_gradient.cpp: the frictionless contact force transferred to the patch DOFs is the
// exact gradient of the penalty energy 1/2 kn w^2 of the deformed boundaries, so the coupled
// contact is conservative (checked against central differences).
#include <gtest/gtest.h>

#include <random>

#include "contact/contact_detection.hpp"
#include "cover/cover_fixtures.hpp"
#include "dynamics/contact_transfer.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

struct Pair {
  ConvexPolygon a = square(0, 0, 2 * kR);
  ConvexPolygon b = regularPolygon(Vec2(2.9 * kR, 1.3 * kR), kR, 5, 0.5);
  PhysicalCover pa = PhysicalCover(coverFor(a, 0.45 * kR), a);
  PhysicalCover pb = PhysicalCover(coverFor(b, 0.45 * kR), b);
  DeformedBoundary ba = DeformedBoundary(pa, a), bb = DeformedBoundary(pb, b);
  ContactPhys phys{7e10, 0, 0, 0};

  std::vector<VertexEdgeGeom> contacts(const Eigen::VectorXd& ua, const Eigen::VectorXd& ub) const {
    return detectContacts({ba.current(ua), bb.current(ub)}, Ig2_Polygon_Polygon_VertexEdgeGeom{});
  }
  Real energy(const Eigen::VectorXd& ua, const Eigen::VectorXd& ub) const {
    Real e = 0;
    for (const auto& g : contacts(ua, ub)) e += contactSpringEnergy(g, phys);
    return e;
  }
};

TEST(ContactTransfer, ForceIsTheGradientOfThePenaltyEnergy) {
  const Pair p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> unit(-1, 1);
  Eigen::VectorXd ua(static_cast<Eigen::Index>(p.pa.dofCount()));
  Eigen::VectorXd ub(static_cast<Eigen::Index>(p.pb.dofCount()));
  for (auto* u : {&ua, &ub})
    for (Eigen::Index i = 0; i < u->size(); ++i) (*u)[i] = 1e-3 * kR * unit(rng);
  ub += p.pb.patchValuesOf([](const Vec2&) -> Vec2 { return Vec2(-0.15 * kR, 0); });
  const auto geoms = p.contacts(ua, ub);
  ASSERT_FALSE(geoms.empty());
  Eigen::VectorXd fa = Eigen::VectorXd::Zero(ua.size()), fb = Eigen::VectorXd::Zero(ub.size());
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty law;
  const auto forces = law.applyAll(geoms, p.phys);
  std::size_t closed = 0;
  for (std::size_t k = 0; k < geoms.size(); ++k) {
    closed += forces[k].state != ContactState::Open;
    auto& fv = geoms[k].vertexBody == 0 ? fa : fb;
    auto& fe = geoms[k].edgeBody == 0 ? fa : fb;
    addContactForce(geoms[k], forces[k], geoms[k].vertexBody == 0 ? p.ba : p.bb,
                    geoms[k].edgeBody == 0 ? p.ba : p.bb, fv, fe);
  }
  ASSERT_GT(closed, 0u);
  const Real fmax = std::max(fa.cwiseAbs().maxCoeff(), fb.cwiseAbs().maxCoeff());
  const Real d = 1e-7 * kR;
  for (int body = 0; body < 2; ++body) {
    const Eigen::VectorXd& f = body == 0 ? fa : fb;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      Eigen::VectorXd up = body == 0 ? ua : ub, um = up;
      up[i] += d;
      um[i] -= d;
      const Real ep = body == 0 ? p.energy(up, ub) : p.energy(ua, up);
      const Real em = body == 0 ? p.energy(um, ub) : p.energy(ua, um);
      EXPECT_NEAR(f[i], -(ep - em) / (2 * d), 1e-5 * fmax) << "body " << body << " dof " << i;
    }
  }
}

}  // namespace
}  // namespace capnmm
