// SPDX-License-Identifier: MIT
#include "integrator/fire_relaxation.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

void validate(const FireParameters& p) {
  if (!std::isfinite(p.alphaStart) || p.alphaStart <= 0 || p.alphaStart >= 1)
    throw inputError("fireAlphaStart: must be in (0, 1) (got ", p.alphaStart, ")");
  if (!std::isfinite(p.alphaShrink) || p.alphaShrink <= 0 || p.alphaShrink > 1)
    throw inputError("fireAlphaShrink: must be in (0, 1] (got ", p.alphaShrink, ")");
  if (p.delay < 0) throw inputError("fireDelay: must be >= 0 steps (got ", p.delay, ")");
}

FireMix fireMix(const FireSums& sums, const FireParameters& p, FireState& state) {
  if (!(sums.power > 0)) {
    state.alpha = p.alphaStart;
    state.positiveSteps = 0;
    ++state.stops;
    return {0, 0};
  }
  FireMix mix{1 - state.alpha, 0};
  if (sums.forceOverMass > 0)
    mix.steer = state.alpha * std::sqrt(sums.kinetic2 / sums.forceOverMass);
  if (++state.positiveSteps > p.delay) state.alpha *= p.alphaShrink;
  return mix;
}

}  // namespace capnmm
