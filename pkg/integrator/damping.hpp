// SPDX-License-Identifier: MIT
// damping.hpp: DampingParameters, Cundall local damping and mass-proportional viscous damping of
// the explicit integrator.
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// DampingParameters: both off by default (an undamped, energy-conserving integration).
struct DampingParameters {
  /// Cundall local damping alpha in [0, 1): each DOF's force f becomes f (1 - alpha sign(f v))
  /// [-]; YADE's default for quasi-static runs is 0.2, 0.7 settles fast.
  Real localDamping = 0;
  /// Mass-proportional viscous damping c >= 0: a force -c m v on every DOF [1/s]; a mode of
  /// angular frequency omega gets the damping ratio c / (2 omega).
  Real viscousDamping = 0;
  /// Deformable grains: Cundall damping of the rigid-body modes as a whole and of the
  /// deformation per DOF (rigid_mode_damping.hpp) instead of per DOF; rigid bodies unchanged.
  bool rigidModes = false;
};

/// Throws InputError naming `local_damping` (alpha outside [0, 1) or not finite) or
/// `viscous_damping` (c < 0 or not finite).
void validate(const DampingParameters& d);

/// Cundall's damped force f (1 - alpha sign(f v)) = f - alpha |f| sign(v) [N/m]; sign(0) = 0.
inline Real cundallDampedForce(Real f, Real v, Real alpha) {
  const Real s = (v > 0) - (v < 0);
  return f - alpha * std::abs(f) * s;
}

/// One half kick h = dt/2 of one DOF (velocity v, mass m, undamped force f, Cundall-damped
/// force fd) with mass-proportional viscous damping c: the first half of a step explicit,
/// v = (1 - c h) v + h fd/m, the second implicit, v = (v + h fd/m) / (1 + c h). Returns the work
/// of the damping force d = fd - f - c m v over the half step (<= 0 when it dissipates).
inline Real halfKickWithDampedForce(Real& v, Real m, Real f, Real fd, Real h, Real c, bool first) {
  if (first) {
    const Real d = fd - f - c * m * v;
    v = (1 - c * h) * v + h * fd / m;
    return d * h * v;
  }
  const Real vHalf = v;
  v = (vHalf + h * fd / m) / (1 + c * h);
  return (fd - f - c * m * v) * h * vHalf;
}

/// The half kick with Cundall damping alpha of this DOF alone: fd = f (1 - alpha sign(f v)).
inline Real dampedHalfKick(Real& v, Real m, Real f, Real h, Real alpha, Real c, bool first) {
  const Real fd = alpha > 0 ? cundallDampedForce(f, v, alpha) : f;
  return halfKickWithDampedForce(v, m, f, fd, h, c, first);
}

}  // namespace capnmm
