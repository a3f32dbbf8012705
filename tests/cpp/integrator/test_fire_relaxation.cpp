// SPDX-License-Identifier: MIT
// test_fire_relaxation.cpp: FIRE's decision rule (fire_relaxation.hpp): a step of negative power
// stops all motion and restarts the mixing, a positive one steers v towards f without changing
// |v| in the kinetic-energy norm when they are parallel, alpha shrinks only after the delay;
// bad constants are refused by name.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "integrator/fire_relaxation.hpp"

namespace capnmm {
namespace {

TEST(FireRelaxation, NegativePowerStopsAndRestartsTheMixing) {
  FireParameters p;
  FireState s;
  s.alpha = 0.02, s.positiveSteps = 40;
  FireSums sums;
  sums.add(1.0, 2.0, -3.0);  // moving against the force
  const FireMix mix = fireMix(sums, p, s);
  EXPECT_EQ(mix.apply(1.0, 2.0, -3.0), 0.0);
  EXPECT_EQ(mix.apply(-7.0, 1.0, 5.0), 0.0);
  EXPECT_EQ(s.alpha, p.alphaStart);
  EXPECT_EQ(s.positiveSteps, 0);
  EXPECT_EQ(s.stops, 1);
  FireSums rest;  // no power at all (at rest): a stop too, harmless
  fireMix(rest, p, s);
  EXPECT_EQ(s.stops, 2);
}

TEST(FireRelaxation, PositivePowerSteersTowardsTheForceInTheEnergyNorm) {
  FireParameters p;
  // Two DOFs of masses 1 and 4 with velocities parallel to a = f / m: |v|_M is kept exactly
  // (v' = (1 - alpha) v + alpha |v|_M a / |a|_M = v when v = |v|_M a / |a|_M).
  const Real m[2] = {1, 4}, f[2] = {2, 8}, v[2] = {0.5, 0.5};  // a = (2, 2), v = a / 4
  FireState s;
  FireSums sums;
  for (int i = 0; i < 2; ++i) sums.add(v[i], m[i], f[i]);
  const FireMix mix = fireMix(sums, p, s);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(mix.apply(v[i], m[i], f[i]), v[i], 1e-15);
  // A velocity across the force turns by alpha towards it and keeps its norm to first order.
  FireState t;
  FireSums across;
  across.add(1.0, 1.0, 1.0), across.add(1.0, 1.0, 0.0);  // v = (1, 1), f = (1, 0)
  const FireMix turn = fireMix(across, p, t);
  const Real vx = turn.apply(1.0, 1.0, 1.0), vy = turn.apply(1.0, 1.0, 0.0);
  EXPECT_NEAR(vy, 1 - p.alphaStart, 1e-15);
  EXPECT_NEAR(vx, 1 - p.alphaStart + p.alphaStart * std::sqrt(2.0), 1e-15);
  EXPECT_GT(vx / vy, 1.0);  // turned towards f
}

TEST(FireRelaxation, AlphaShrinksOnlyAfterTheDelay) {
  FireParameters p;
  p.delay = 3;
  FireState s;
  FireSums sums;
  sums.add(1.0, 1.0, 1.0);
  for (int k = 1; k <= 3; ++k) {
    fireMix(sums, p, s);
    EXPECT_EQ(s.alpha, p.alphaStart) << "step " << k;
  }
  fireMix(sums, p, s);
  EXPECT_DOUBLE_EQ(s.alpha, p.alphaStart * p.alphaShrink);
  EXPECT_EQ(s.stops, 0);
}

TEST(FireRelaxation, BadConstantsAreRefusedByName) {
  auto message = [](FireParameters p) {
    try {
      validate(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  FireParameters p;
  EXPECT_EQ(message(p), "");
  p.alphaStart = 1;
  EXPECT_EQ(message(p).rfind("fireAlphaStart:", 0), 0u);
  p = {}, p.alphaStart = std::nan("");
  EXPECT_EQ(message(p).rfind("fireAlphaStart:", 0), 0u);
  p = {}, p.alphaShrink = 0;
  EXPECT_EQ(message(p).rfind("fireAlphaShrink:", 0), 0u);
  p = {}, p.delay = -1;
  EXPECT_EQ(message(p).rfind("fireDelay:", 0), 0u);
}

}  // namespace
}  // namespace capnmm
