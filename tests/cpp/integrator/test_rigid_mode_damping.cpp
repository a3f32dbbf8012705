// SPDX-License-Identifier: MIT
// test_rigid_mode_damping.cpp: Cundall damping with the rigid modes split off (damping.rigidModes)
// on a free grain that drifts and spins while it vibrates: per-DOF damping slows the drift (the
// artefact), the split keeps momentum and angular momentum to round-off while it still kills the
// vibration; energy balances; a uniform force accelerates the grain at (1 - alpha) f / m, as
// YADE damps a rigid body.
#include <gtest/gtest.h>

#include <cstdio>

#include "integrator/rigid_mode_damping.hpp"
#include "integrator_fixtures.hpp"

namespace capnmm {
namespace {

using namespace integrator_test;

constexpr Real kDrift = 1.0;  // drift speed [m/s], above the vibration's ~0.5 m/s

/// Linear momentum (x, y) and angular momentum about the origin of the grain's patch DOFs.
Eigen::Vector3d momenta(const SquareGrain& g, const GrainState& s) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < g.cover.patches().size(); ++k) {
    const auto i = static_cast<Eigen::Index>(2 * k);
    const Vec2 x = g.cover.patches()[k].position + Vec2(s.u[i], s.u[i + 1]);
    p[0] += s.mass[i] * s.v[i];
    p[1] += s.mass[i + 1] * s.v[i + 1];
    p[2] += x.x() * s.mass[i + 1] * s.v[i + 1] - x.y() * s.mass[i] * s.v[i];
  }
  return p;
}

/// The square released from a stretch eps_xx = 1e-4, drifting at kDrift along (1, -1/2) and
/// spinning at 2e4 rad/s about its centre.
GrainState driftingVibratingSquare(const SquareGrain& g) {
  GrainState s = makeGrainState(g.cover, g.material);
  Mat2 stretch = Mat2::Zero(), spin;
  stretch(0, 0) = 1e-4;
  spin << 0, -2e4, 2e4, 0;
  s.u = linearField(g.cover, Vec2(0, 0), stretch, g.centre);
  s.v = linearField(g.cover, kDrift * Vec2(1, -0.5), spin, g.centre);
  return s;
}

struct DriftRun {
  Eigen::Vector3d p0, p1;  ///< momenta before and after
  Real w0 = 0, w1 = 0;     ///< elastic energy before and after [J/m]
  Real balance = 0;        ///< (K + W + dissipated - E0) / E0
  Real minStepDissipation = 0;
};

DriftRun drift(bool rigidModes, std::size_t steps) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  GrainState s = driftingVibratingSquare(g);
  DampingParameters damping;
  damping.localDamping = 0.5;
  damping.rigidModes = rigidModes;
  const CoverIntegrator integ(g.cover, g.material, dt, damping);
  DriftRun out;
  out.p0 = momenta(g, s);
  out.w0 = elasticEnergy(g.cover, g.material, s.u);
  const Real e0 = totalEnergy(g, s);
  Real dissipated = 0;
  out.minStepDissipation = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < steps; ++i) {
    integ.step(s);
    out.minStepDissipation = std::min(out.minStepDissipation, s.dampingDissipation - dissipated);
    dissipated = s.dampingDissipation;
  }
  out.p1 = momenta(g, s);
  out.w1 = elasticEnergy(g.cover, g.material, s.u);
  out.balance = (totalEnergy(g, s) + s.dampingDissipation - e0) / e0;
  return out;
}

}  // namespace

TEST(RigidModeDamping, PerDofDampingSlowsADriftingVibratingGrain) {
  const DriftRun r = drift(false, 3000);
  const Real lost = 1 - r.p1[0] / r.p0[0];
  std::printf("per DOF: drift momentum lost %.3e, W/W0 %.3e\n", lost, r.w1 / r.w0);
  EXPECT_GT(lost, 0.05);  // the artefact the split removes: damping pushes on the whole grain
}

TEST(RigidModeDamping, SplitKeepsMomentaAndStillKillsTheVibration) {
  const DriftRun r = drift(true, 3000);
  const Eigen::Vector3d change = (r.p1 - r.p0).cwiseQuotient(r.p0).cwiseAbs();
  std::printf(
      "split: relative momentum change x %.2e y %.2e angular %.2e, W/W0 %.3e, energy "
      "balance %.2e, smallest step dissipation %.2e J/m\n",
      change[0], change[1], change[2], r.w1 / r.w0, r.balance, r.minStepDissipation);
  EXPECT_LT(change[0], 1e-10);
  EXPECT_LT(change[1], 1e-10);
  // Angular momentum: corotational forces are torque-free, the damping's torque is alpha |T|.
  EXPECT_LT(change[2], 1e-6);
  EXPECT_LT(r.w1, 1e-4 * r.w0);                    // the vibration is damped out
  EXPECT_LE(std::abs(r.balance), 0.01);            // K + W + dissipated = E0
  EXPECT_GE(r.minStepDissipation, -1e-12 * r.w0);  // every step dissipates
}

TEST(RigidModeDamping, UniformForceAcceleratesAtOneMinusAlpha) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material), alpha = 0.3, gy = -9.81;
  GrainState s = makeGrainState(g.cover, g.material);
  for (Eigen::Index i = 1; i < s.u.size(); i += 2) s.externalForce[i] = s.mass[i] * gy;
  s.v.setConstant(0);
  for (Eigen::Index i = 1; i < s.v.size(); i += 2) s.v[i] = -1e-3;  // moving with the force
  DampingParameters damping;
  damping.localDamping = alpha;
  damping.rigidModes = true;
  const CoverIntegrator integ(g.cover, g.material, dt, damping);
  const std::size_t steps = 500;
  integ.run(s, steps);
  const Real expected = -1e-3 + (1 - alpha) * gy * steps * dt;
  Real momentum = 0, mass = 0;
  for (Eigen::Index i = 1; i < s.v.size(); i += 2)
    momentum += s.mass[i] * s.v[i], mass += s.mass[i];
  const Real error = std::abs(momentum / mass / expected - 1);
  std::printf("uniform force: mean v / (v0 + (1 - alpha) g t) - 1 = %.2e\n", error);
  EXPECT_LT(error, 1e-12);
}

TEST(RigidModeDamping, FewerThanTwoMassivePatchesFallBackToPerDof) {
  const Eigen::VectorXd f = (Eigen::VectorXd(4) << 1, -2, 3, 4).finished();
  const Eigen::VectorXd v = (Eigen::VectorXd(4) << 1, 1, -1, 0).finished();
  const Eigen::VectorXd m = (Eigen::VectorXd(4) << 2, 2, 0, 0).finished();
  const Eigen::VectorXd x = (Eigen::VectorXd(4) << 0, 0, 1, 0).finished();
  Eigen::VectorXd d;
  rigidModeDampedForce(f, v, m, x, 0.5, d);
  EXPECT_DOUBLE_EQ(d[0], 0.5);   // 1 - 0.5 |1| sign(1)
  EXPECT_DOUBLE_EQ(d[1], -3.0);  // -2 - 0.5 |-2| sign(1)
  EXPECT_DOUBLE_EQ(d[2], 4.5);   // no mass: per DOF, 3 - 0.5 |3| sign(-1)
  EXPECT_DOUBLE_EQ(d[3], 4.0);   // v = 0: undamped
}

}  // namespace capnmm
