// SPDX-License-Identifier: MIT
// test_critical_time_step.cpp: the Gershgorin bound of the highest natural frequency is an upper
// bound and a tight one (within a factor 2 of the exact value from a dense eigen-solve), for
// several grain shapes and spacings; the p-wave speed.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <random>

#include "integrator_fixtures.hpp"

namespace capnmm {
namespace {

using namespace integrator_test;

Real exactMaxFrequency(const PhysicalCover& pc, const ElasticMaterial& mat) {
  const Eigen::MatrixXd K(assembleStiffness(pc, mat));
  const Eigen::VectorXd s = assembleLumpedMass(pc, mat).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = s.asDiagonal() * K * s.asDiagonal();
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff());
}

TEST(CriticalTimeStep, GershgorinBoundIsSafeAndTight) {
  std::mt19937 rng(11);
  const std::vector<ConvexPolygon> grains = {
      square(0.13 * kR, -0.21 * kR, 2 * kR), regularPolygon(Vec2(0.3 * kR, 0.1 * kR), kR, 6, 0.2),
      randomConvexPolygon(rng, Vec2(-0.4 * kR, 0.7 * kR), kR, 11)};
  for (PlaneModel model : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress}) {
    const ElasticMaterial mat = quartz(model);
    for (const auto& grain : grains)
      for (Real h : {0.45 * kR, 0.3 * kR}) {
        const PhysicalCover pc(coverFor(grain, h), grain);
        const Real exact = exactMaxFrequency(pc, mat), bound = maxFrequencyBound(pc, mat);
        EXPECT_GE(bound, exact * (1 - 1e-12));
        EXPECT_LE(bound, 2 * exact);
        std::printf("omega_hat / omega_max = %.3f\n", bound / exact);
        EXPECT_NEAR(criticalTimeStep(pc, mat), 2 / bound, 1e-12 / bound);
      }
  }
}

TEST(CriticalTimeStep, AltitudeRuleIsUnsafeForRimPatches) {
  // The square's rim patches (nodes just outside the grain) have small lumped mass rho A w(c) but
  // full stiffness A E |g|^2, so omega_max far exceeds c_p / altitude: the classical rule would
  // overshoot the true limit 2 / omega_max; the Gershgorin step stays below it.
  const SquareGrain g;
  const Real limit = 2 / exactMaxFrequency(g.cover, g.material);
  std::printf("square: 2/omega_max %.3e s, Gershgorin %.3e s, altitude rule %.3e s\n", limit,
              criticalTimeStep(g.cover, g.material), altitudeTimeStep(g.cover, g.material));
  EXPECT_GT(altitudeTimeStep(g.cover, g.material), 2 * limit);
  EXPECT_LE(criticalTimeStep(g.cover, g.material), limit);
}

TEST(CriticalTimeStep, PWaveSpeed) {
  const Real E = 70e9, nu = 0.25, rho = 2650;
  EXPECT_NEAR(pWaveSpeed(quartz()), std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho)),
              1e-9);
  EXPECT_NEAR(pWaveSpeed(quartz(PlaneModel::PlaneStress)), std::sqrt(E / ((1 - nu * nu) * rho)),
              1e-9);
}

}  // namespace
}  // namespace capnmm
