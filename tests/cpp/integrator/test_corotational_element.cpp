// SPDX-License-Identifier: MIT
// test_corotational_element.cpp: the corotational element: polar decomposition, rigid rotations
// of any size give no stress and no force, a rotated stretch gives the unrotated stress, and the
// internal force is the exact gradient of the strain energy.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "integrator_fixtures.hpp"

namespace capnmm {
namespace {

using namespace integrator_test;

TEST(Corotational, PolarDecompositionOfRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> d(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    Mat2 F;
    F << d(rng), d(rng), d(rng), d(rng);
    if (F.determinant() < 1e-3) F.col(0).swap(F.col(1));
    if (F.determinant() < 1e-3) continue;
    const PolarDecomposition p = polarDecompose(F);
    EXPECT_LE((p.R * p.U - F).norm(), 1e-14);
    EXPECT_LE((p.R.transpose() * p.R - Mat2::Identity()).norm(), 1e-14);
    EXPECT_NEAR(p.R.determinant(), 1, 1e-14);
    EXPECT_GT(p.U.trace(), 0);
    EXPECT_GT(p.U.determinant(), 0);  // positive definite
  }
}

TEST(Corotational, RigidRotationOfAnyAngleGivesNoStressAndNoForce) {
  const SquareGrain g;
  const Real E = g.material.youngModulus();
  const Real forceScale = E * g.cover.mathematicalCover().spacing();  // A E |g| ~ E h [N/m]
  for (Real angle : {0.3, kPi / 2, 2.0, kPi - 0.01, 4.0, -1.2}) {
    const Eigen::VectorXd u = linearField(g.cover, Vec2(0.3 * kR, -0.7 * kR),
                                          rotation(angle) - Mat2::Identity(), g.centre);
    // Round-off only: strains ~1e-16, so 1e-12 E leaves four orders of margin.
    EXPECT_LE(maxElementStress(g.cover, g.material, u), 1e-12 * E) << "angle " << angle;
    EXPECT_LE(internalForce(g.cover, g.material, u).cwiseAbs().maxCoeff(), 1e-12 * forceScale);
    for (const auto& r : elementResponses(g.cover, g.material, u))
      EXPECT_NEAR(std::remainder(r.rotation - angle, 2 * kPi), 0, 1e-12);
  }
  // The linear small-strain element would see a spurious strain 1 - cos(90 deg) = 1 here.
  const Eigen::VectorXd u90 =
      linearField(g.cover, Vec2(0, 0), rotation(kPi / 2) - Mat2::Identity(), g.centre);
  const auto& e0 = g.cover.elements().front();
  EXPECT_NEAR(elementStrain(e0, gatherElementDisplacement(e0, u90))[0], -1, 1e-12);
}

TEST(Corotational, RotatedStretchGivesTheUnrotatedStress) {
  const SquareGrain g;
  Mat2 Us;  // symmetric stretch U = I + eps
  Us << 1 + 2e-3, 0.5e-3, 0.5e-3, 1 - 1e-3;
  const Voigt eps(2e-3, -1e-3, 1e-3);
  const Voigt sig = g.material.elasticity() * eps;
  for (Real angle : {0.0, 0.7, kPi / 2, 2.5}) {
    const Eigen::VectorXd u =
        linearField(g.cover, Vec2(0, 0), rotation(angle) * Us - Mat2::Identity(), g.centre);
    Real energy = 0;
    for (const auto& r : elementResponses(g.cover, g.material, u)) {
      EXPECT_LE((r.strain - eps).norm(), 1e-12 * eps.norm());
      EXPECT_LE((r.stress - sig).norm(), 1e-10 * sig.norm());
      Mat2 s;
      s << sig[0], sig[2], sig[2], sig[1];
      const Mat2 sg = rotation(angle) * s * rotation(angle).transpose();
      EXPECT_LE((stressInGlobalFrame(r) - Voigt(sg(0, 0), sg(1, 1), sg(0, 1))).norm(),
                1e-10 * sig.norm());
      energy += r.energy;
    }
    EXPECT_NEAR(energy, 0.5 * g.cover.area() * sig.dot(eps), 1e-10 * energy);
  }
}

TEST(Corotational, InternalForceIsTheGradientOfTheStrainEnergy) {
  const SquareGrain g;
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> d(-1, 1);
  // A large rotation plus a random 1e-3 deformation of every patch.
  Eigen::VectorXd u = linearField(g.cover, Vec2(0, 0), rotation(1.1) - Mat2::Identity(), g.centre);
  for (Eigen::Index i = 0; i < u.size(); ++i) u[i] += 1e-3 * kR * d(rng);
  const Eigen::VectorXd f = internalForce(g.cover, g.material, u);
  const Real delta = 1e-6 * 1e-3 * kR;  // central difference step [m]
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    Eigen::VectorXd up = u, um = u;
    up[i] += delta;
    um[i] -= delta;
    const Real fd =
        (elasticEnergy(g.cover, g.material, up) - elasticEnergy(g.cover, g.material, um)) /
        (2 * delta);
    // Central differences: O(delta^2) truncation, round-off ~1e-16 W / delta ~ 1e-6 |f|.
    EXPECT_NEAR(fd, f[i], 1e-5 * f.cwiseAbs().maxCoeff()) << "dof " << i;
  }
}

}  // namespace
}  // namespace capnmm
