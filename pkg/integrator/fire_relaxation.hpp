// SPDX-License-Identifier: MIT
// fire_relaxation.hpp: FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gaehler,
// Moseler, Gumbsch, PRL 97, 170201, 2006), at a fixed time step: a quasi-static relaxation that
// steers the velocities towards the force while the power F.v is positive and stops all motion
// the step it turns negative (the system then falls afresh from rest, downhill).
//
// At each step, with the synchronous v(n) and f(n) of every free DOF (mass m):
//   P = sum f v;  P > 0: v <- (1 - alpha) v + alpha |v|_M a / |a|_M,  a = f / m,
//   |x|_M = sqrt(sum m x^2) (the kinetic-energy norm, so the steering does not favour light
//   DOFs); after `delay` steps of positive power alpha <- alpha * alphaShrink;
//   P <= 0: v <- 0, alpha <- alphaStart.
// The time step stays the scene's (FIRE's dt growth is left out: the step is already at the
// stability bound of the density-scaled grains). Rest is what it is without FIRE: f = 0.
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// FireParameters: FIRE's constants (the paper's defaults); off unless `enabled`.
struct FireParameters {
  bool enabled = false;
  Real alphaStart = 0.1;    ///< mixing after a stop, in (0, 1) [-]
  Real alphaShrink = 0.99;  ///< factor on alpha each step past the delay, in (0, 1] [-]
  long delay = 5;           ///< steps of positive power before alpha shrinks, >= 0 [-]
};

/// Throws InputError naming `fireAlphaStart`, `fireAlphaShrink` or `fireDelay` (the Python
/// attributes of NmmIntegrator).
void validate(const FireParameters& p);

/// FireState: FIRE's memory from step to step (checkpointed with the scene).
struct FireState {
  Real alpha = 0.1;        ///< the current mixing [-]
  long positiveSteps = 0;  ///< steps of positive power since the last stop [-]
  long stops = 0;          ///< stops so far [-]
};

/// FireSums: the step's sums over all free DOFs, at v(n) and f(n).
struct FireSums {
  Real power = 0;          ///< sum f v [W/m]
  Real kinetic2 = 0;       ///< sum m v^2 (twice the kinetic energy) [J/m]
  Real forceOverMass = 0;  ///< sum f^2 / m [N^2/(m kg)]
  void add(Real v, Real m, Real f) {
    power += f * v, kinetic2 += m * v * v, forceOverMass += f * f / m;
  }
  void add(const FireSums& o) {
    power += o.power, kinetic2 += o.kinetic2, forceOverMass += o.forceOverMass;
  }
};

/// FireMix: what this step does to every free DOF's velocity: v <- keep v + steer f / m.
struct FireMix {
  Real keep = 1;   ///< [-]
  Real steer = 0;  ///< [s] (|v|_M / |a|_M times alpha)
  Real apply(Real v, Real m, Real f) const { return keep * v + steer * f / m; }
};

/// FIRE's decision for this step from its sums; advances `state`.
FireMix fireMix(const FireSums& sums, const FireParameters& p, FireState& state);

}  // namespace capnmm
