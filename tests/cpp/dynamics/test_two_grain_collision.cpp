// SPDX-License-Identifier: MIT
// test_two_grain_collision.cpp: two identical deformable square grains collide head-on with
// equal and opposite velocities (undamped, frictionless): linear momentum is conserved to
// round-off, kinetic + elastic + contact spring energy is conserved, and they rebound with
// reversed velocities.
#include <gtest/gtest.h>

#include <cstdio>

#include "cover/cover_fixtures.hpp"
#include "dynamics/multi_grain_stepper.hpp"
#include "integrator/corotational_forces.hpp"
#include "integrator/critical_time_step.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

/// Centre-of-mass velocity of a grain [m/s].
Vec2 centreVelocity(const GrainState& s) { return linearMomentum(s) / (0.5 * s.mass.sum()); }

Real totalEnergy(const MultiGrainStepper& st) {
  Real e = st.contactEnergy();
  for (const DeformableGrain& g : st.grains())
    e += kineticEnergy(g.state) + elasticEnergy(g.cover, g.material, g.state.u);
  return e;
}

struct CollisionRun {
  Real momentumError = 0;       ///< max |P_total| / (m v0) [-]
  Real energyError = 0;         ///< max |E - E0| / E0 [-]
  Real peakContactEnergy = 0;   ///< max contact energy / E0 [-]
  Real speedRatio[2] = {0, 0};  ///< |v_after| / v0 per grain [-]
  Real reversedX[2] = {0, 0};   ///< v_after.x / v_before.x [-]
  std::size_t steps = 0, contactSteps = 0;
  Real dt = 0;
};

CollisionRun collide(Real beta, Real hOverR = 0.45, Real reachOverH = 0.05) {
  const Real v0 = 1.0, side = 2 * kR, h = hOverR * kR, gap = 0.002 * kR;
  const ConvexPolygon a = square(0.13 * kR, -0.21 * kR, side);
  const ConvexPolygon b = square(0.13 * kR + side + gap, -0.21 * kR, side);
  std::vector<DeformableGrain> grains;
  for (const ConvexPolygon* p : {&a, &b})
    grains.emplace_back(*p, coverFor(*p, h), quartz(), GrainMat{70e9, 0, 0});
  MultiGrainOptions opt;
  opt.ip2.beta = beta;
  opt.ig.reach = reachOverH * h;
  MultiGrainStepper st(std::move(grains), opt);
  const Real sign[2] = {1, -1};
  for (int g = 0; g < 2; ++g) {
    GrainState& s = st.grains()[g].state;
    for (Eigen::Index i = 0; i < s.v.size(); i += 2) s.v[i] = sign[g] * v0;
  }
  CollisionRun out;
  out.dt = st.timeStep();
  const Real m = 0.5 * st.grains()[0].state.mass.sum();
  st.refreshContacts();
  const Real e0 = totalEnergy(st);
  bool touched = false;
  std::size_t separatedFor = 0;
  while (out.steps < 200000 && separatedFor < 200) {
    st.step();
    ++out.steps;
    const Vec2 P = linearMomentum(st.grains()[0].state) + linearMomentum(st.grains()[1].state);
    out.momentumError = std::max(out.momentumError, P.norm() / (m * v0));
    out.energyError = std::max(out.energyError, std::abs(totalEnergy(st) - e0) / e0);
    out.peakContactEnergy = std::max(out.peakContactEnergy, st.contactEnergy() / e0);
    const bool inContact = !st.contactForces().empty() && st.contactEnergy() > 0;
    if (inContact) ++out.contactSteps;
    touched = touched || inContact;
    const Real vx0 = centreVelocity(st.grains()[0].state).x();
    separatedFor = touched && !inContact && vx0 < 0 ? separatedFor + 1 : 0;
  }
  for (int g = 0; g < 2; ++g) {
    const Vec2 v = centreVelocity(st.grains()[g].state);
    out.speedRatio[g] = v.norm() / v0;
    out.reversedX[g] = -v.x() / (sign[g] * v0);
  }
  std::printf(
      "collision beta %.3g h %.3g R reach %.3g h: dt %.3e s (grain %.3e s), %zu steps (%zu in "
      "contact), |P|/(m v0) %.2e, "
      "energy "
      "error %.2e, peak contact energy %.3f E0, |v|/v0 = %.4f %.4f, vx/vx0 = %.4f %.4f\n",
      beta, hOverR, reachOverH, out.dt,
      criticalTimeStep(st.grains()[0].cover, st.grains()[0].material), out.steps, out.contactSteps,
      out.momentumError, out.energyError, out.peakContactEnergy, out.speedRatio[0],
      out.speedRatio[1], out.reversedX[0], out.reversedX[1]);
  return out;
}

// kn = beta E_h: beta = 0.1 is a contact much softer than the grains (each face ~ E), beta = 10
// the default, much stiffer. Undamped and frictionless, all must conserve momentum to round-off
// and K + W + 1/2 kn w^2 (measured <= 1.7e-4 at h = 0.45 R, <= 1.1e-3 at h = 0.2 R).
TEST(TwoGrainCollision, HeadOnConservesMomentumAndEnergy) {
  for (Real h : {0.45, 0.2})
    for (Real beta : {0.1, 1.0, 10.0}) {
      const CollisionRun r = collide(beta, h);
      EXPECT_GT(r.contactSteps, 100u) << "beta " << beta << " h " << h;
      EXPECT_LE(r.momentumError, 1e-12) << "beta " << beta << " h " << h;
      EXPECT_LE(r.energyError, 0.02) << "beta " << beta << " h " << h;
      for (int g = 0; g < 2; ++g) {
        // Both rebound along x; the speed lost went into the grains' vibration (measured 0.960
        // at beta 10, h = 0.45 R: a stiff contact excites the coarse grains' elastic modes).
        EXPECT_GT(r.reversedX[g], 0.9) << "beta " << beta << " h " << h;
        EXPECT_LE(r.speedRatio[g], 1.0 + 1e-6) << "beta " << beta << " h " << h;
      }
    }
}

// The grains rebound with reversed velocities, |v_after| / |v_before| within 2 % of 1, when
// little vibration is left in them: a contact much softer than the grains (beta 0.1, measured
// 0.9938 at h = 0.45 R), or a fine enough cover (the default beta 10: 0.960, 0.970, 0.980,
// 0.982, 0.987 at h/R = 0.45, 0.3, 0.25, 0.2, 0.15; beta 1 at h = 0.2 R: 0.986).
TEST(TwoGrainCollision, ReboundReversesTheVelocities) {
  const CollisionRun runs[] = {collide(0.1, 0.45), collide(1.0, 0.2), collide(10.0, 0.15)};
  for (const CollisionRun& r : runs)
    for (int g = 0; g < 2; ++g) {
      EXPECT_NEAR(r.speedRatio[g], 1.0, 0.02);
      EXPECT_NEAR(r.reversedX[g], 1.0, 0.02);
    }
}

}  // namespace
}  // namespace capnmm
