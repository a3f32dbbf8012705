// SPDX-License-Identifier: MIT
// test_cover_integrator.cpp: explicit dynamics of one free deformable grain: a rigid spin through
// more than 90 deg creates only the physical centrifugal stress and conserves kinetic energy, a
// rigid translation is exact, a released stretch vibrates with conserved energy, the step is
// stable at 0.9 of the critical estimate and diverges at 3x, Cundall damping brings the grain to
// rest, and bad inputs are rejected.
#include <gtest/gtest.h>

#include <cstdio>

#include "integrator_fixtures.hpp"

namespace capnmm {
namespace {

using namespace integrator_test;

/// The square released from a uniform stretch eps_xx = 1e-4 about its centre, at rest.
GrainState stretchedSquare(const SquareGrain& g) {
  GrainState s = makeGrainState(g.cover, g.material);
  Mat2 G = Mat2::Zero();
  G(0, 0) = 1e-4;
  s.u = linearField(g.cover, Vec2(0, 0), G, g.centre);
  return s;
}

/// Result of spinning the free square through 2 rad (115 deg) in `steps` undamped steps.
struct SpinRun {
  Real omega = 0;          ///< angular velocity [rad/s]
  Real angle = 0;          ///< omega t at the end [rad]
  Real maxStress = 0;      ///< largest |stress component| seen, sampled every 50 steps [Pa]
  Real maxKeError = 0;     ///< largest |K - K0| / K0 seen [-]
  Real maxAngleError = 0;  ///< largest |element rotation - omega t| at the end [rad]
};

SpinRun spin(const SquareGrain& g, std::size_t steps) {
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  SpinRun out;
  out.omega = 2.0 / (steps * dt);
  GrainState s = makeGrainState(g.cover, g.material);
  Mat2 W;  // v = omega x (x - c)
  W << 0, -out.omega, out.omega, 0;
  s.v = linearField(g.cover, Vec2(0, 0), W, g.centre);
  const CoverIntegrator integ(g.cover, g.material, dt);
  const Real ke0 = kineticEnergy(s);
  for (std::size_t i = 0; i < steps; ++i) {
    integ.step(s);
    if (i % 50 == 0 || i + 1 == steps) {
      out.maxStress = std::max(out.maxStress, maxElementStress(g.cover, g.material, s.u));
      out.maxKeError = std::max(out.maxKeError, std::abs(kineticEnergy(s) - ke0) / ke0);
    }
  }
  out.angle = out.omega * s.time;
  for (const auto& resp : elementResponses(g.cover, g.material, s.u))
    out.maxAngleError = std::max(out.maxAngleError, std::abs(resp.rotation - out.angle));
  return out;
}

TEST(CoverIntegrator, FreeSpinCreatesNoSpuriousStressAndConservesKineticEnergy) {
  const SquareGrain g;
  const SpinRun run = spin(g, 10000);
  // Physical scale: a spinning body carries the centrifugal stress ~ rho omega^2 r^2 (r the
  // half-diagonal; a disk's peak is (3 + nu)/8 rho omega^2 r^2), and a sudden spin-up may at most
  // double the static response. A linear (non-corotational) element would instead show
  // E (1 - cos theta) ~ E at 90 deg, over 1e4 times the stress seen here.
  const Real r = std::sqrt(2.0) * kR;
  const Real centrifugal = g.material.density() * run.omega * run.omega * r * r;
  const Real dtCrit = criticalTimeStep(g.cover, g.material);
  const Real cp = pWaveSpeed(g.material), h = g.cover.mathematicalCover().spacing();
  std::printf(
      "spin: dt_crit %.3e s = %.3f h / c_p (altitude rule %.3e s), %zu patches, %zu "
      "elements\n",
      dtCrit, dtCrit * cp / h, altitudeTimeStep(g.cover, g.material), g.cover.patches().size(),
      g.cover.elements().size());
  std::printf(
      "spin: %.3f rad, max stress %.3e Pa = %.3e rho omega^2 r^2 = %.3e E omega h/c_p = "
      "%.3e E, max |dK|/K0 %.3e, angle error %.3e rad\n",
      run.angle, run.maxStress, run.maxStress / centrifugal,
      run.maxStress / (g.material.youngModulus() * run.omega * h / cp),
      run.maxStress / g.material.youngModulus(), run.maxKeError, run.maxAngleError);
  EXPECT_GE(run.angle, kPi / 2);
  EXPECT_LE(run.maxAngleError, 1e-3 * run.angle);  // every element turns with the grain
  EXPECT_LE(run.maxStress, 2 * centrifugal);
  EXPECT_LE(run.maxKeError, 5e-3);
}

TEST(CoverIntegrator, SpinStressIsCentrifugalScalingWithOmegaSquared) {
  // Halving omega (same 2 rad in twice the steps) divides the stress by ~4: it is the physical
  // centrifugal stress rho omega^2 r^2, not an artefact of the rotation angle.
  const SquareGrain g;
  const SpinRun fast = spin(g, 10000), slow = spin(g, 20000);
  const Real ratio = fast.maxStress / slow.maxStress;
  std::printf("spin: stress(omega) / stress(omega/2) = %.3f\n", ratio);
  EXPECT_GT(ratio, 3);
  EXPECT_LT(ratio, 5);
}

TEST(CoverIntegrator, RigidTranslationIsExactAndStressFree) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  GrainState s = makeGrainState(g.cover, g.material);
  const Vec2 v0(3.0, -2.0);  // [m/s]
  s.v = linearField(g.cover, v0, Mat2::Zero(), g.centre);
  const CoverIntegrator integ(g.cover, g.material, dt);
  integ.run(s, 10000);
  const Eigen::VectorXd expected = linearField(g.cover, v0 * s.time, Mat2::Zero(), g.centre);
  EXPECT_LE((s.u - expected).cwiseAbs().maxCoeff(), 1e-12 * (v0 * s.time).norm());
  // Round-off: sum_k g_k = 0 holds to ~eps |g|, so F - I ~ eps |u| / h, whose force ~A E (F - I)/h
  // gives a patch an acceleration up to ~omega_hat^2 h (F - I): dv ~ eps |u| omega_hat^2 t.
  const Real omegaHat = maxFrequencyBound(g.cover, g.material);
  const Real roundOff = 1e-16 * (v0 * s.time).norm() * omegaHat * omegaHat * s.time;
  const Real dv = (s.v - linearField(g.cover, v0, Mat2::Zero(), g.centre)).cwiseAbs().maxCoeff();
  std::printf("translation: |dv| %.3e m/s (round-off scale %.3e), u %.3e m\n", dv, roundOff,
              (v0 * s.time).norm());
  EXPECT_LE(dv, roundOff);
  EXPECT_LE(maxElementStress(g.cover, g.material, s.u), 1e-12 * g.material.youngModulus());
}

TEST(CoverIntegrator, ReleasedStretchVibratesWithConservedEnergy) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  GrainState s = stretchedSquare(g);
  const CoverIntegrator integ(g.cover, g.material, dt);
  const Real e0 = totalEnergy(g, s), w0 = elasticEnergy(g.cover, g.material, s.u);
  Real maxError = 0, minElastic = w0, maxKinetic = 0;
  for (int i = 0; i < 10000; ++i) {
    integ.step(s);
    const Real w = elasticEnergy(g.cover, g.material, s.u), k = kineticEnergy(s);
    maxError = std::max(maxError, std::abs(w + k - e0) / e0);
    minElastic = std::min(minElastic, w);
    maxKinetic = std::max(maxKinetic, k);
  }
  std::printf("vibration: max |dE|/E0 %.3e, min W/W0 %.3f, max K/W0 %.3f, momentum %.3e\n",
              maxError, minElastic / w0, maxKinetic / w0, linearMomentum(s).norm());
  EXPECT_LE(maxError, 0.01);
  EXPECT_LE(minElastic, 0.5 * w0);  // it does oscillate: energy goes into motion and back
  EXPECT_GE(maxKinetic, 0.5 * w0);
}

TEST(CoverIntegrator, StableBelowAndDivergentAboveTheCriticalStep) {
  const SquareGrain g;
  const Real dtCrit = criticalTimeStep(g.cover, g.material);
  for (Real factor : {0.9, 3.0}) {
    GrainState s = stretchedSquare(g);
    const CoverIntegrator integ(g.cover, g.material, factor * dtCrit);
    const Real e0 = totalEnergy(g, s);
    Real growth = 1;
    int i = 0;
    for (; i < 10000 && growth <= 10; ++i) {
      integ.step(s);
      const Real e = totalEnergy(g, s);
      growth = std::isfinite(e) ? std::max(growth, e / e0) : HUGE_VAL;
    }
    std::printf("dt = %.1f dt_crit: max E/E0 %.3e after %d steps\n", factor, growth, i);
    if (factor < 1)
      EXPECT_LE(growth, 1.01);
    else
      EXPECT_GT(growth, 10);
  }
}

TEST(CoverIntegrator, CundallDampingBringsAReleasedGrainToRest) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  GrainState s = stretchedSquare(g);
  DampingParameters damping;
  damping.localDamping = 0.7;
  const CoverIntegrator integ(g.cover, g.material, dt, damping);
  const Real w0 = elasticEnergy(g.cover, g.material, s.u);
  int i = 0;
  for (; i < 20000 && !(i > 0 && kineticEnergy(s) < 1e-6 * w0); ++i) integ.step(s);
  const Real balance = (totalEnergy(g, s) + s.dampingDissipation - w0) / w0;
  std::printf("cundall 0.7: K < 1e-6 W0 after %d steps, W/W0 %.3e, energy balance %.3e\n", i,
              elasticEnergy(g.cover, g.material, s.u) / w0, balance);
  EXPECT_LE(std::abs(balance), 0.01);  // K + W + dissipated = W0
  EXPECT_LT(kineticEnergy(s), 1e-6 * w0);
  EXPECT_LE(i, 2000);
}

TEST(CoverIntegrator, ViscousDampingDecaysTheEnergy) {
  const SquareGrain g;
  const Real dt = 0.9 * criticalTimeStep(g.cover, g.material);
  GrainState s = stretchedSquare(g);
  DampingParameters damping;
  damping.viscousDamping = 0.05 / dt;
  const CoverIntegrator integ(g.cover, g.material, dt, damping);
  const Real e0 = totalEnergy(g, s);
  integ.run(s, 2000);
  const Real balance = (totalEnergy(g, s) + s.dampingDissipation - e0) / e0;
  std::printf("viscous: E/E0 %.3e after 2000 steps, energy balance %.3e\n", totalEnergy(g, s) / e0,
              balance);
  EXPECT_LE(std::abs(balance), 0.01);
  EXPECT_LT(totalEnergy(g, s), 1e-3 * e0);
}

TEST(CoverIntegrator, BadInputsNameTheField) {
  const SquareGrain g;
  for (Real dt : {0.0, -1e-9, std::nan("")})
    expectInputError([&] { CoverIntegrator(g.cover, g.material, dt); }, "time_step");
  for (Real alpha : {-0.1, 1.0, 1.5}) {
    DampingParameters d;
    d.localDamping = alpha;
    expectInputError([&] { CoverIntegrator(g.cover, g.material, 1e-9, d); }, "local_damping");
  }
  DampingParameters d;
  d.viscousDamping = -1;
  expectInputError([&] { CoverIntegrator(g.cover, g.material, 1e-9, d); }, "viscous_damping");
}

}  // namespace
}  // namespace capnmm
