// SPDX-License-Identifier: MIT
// pendular_bridge.hpp: PendularBridgeForce, the closed-form liquid bridge between two disks at
// one meniscus radius (the classic pairwise "toroidal" DEM bridge, in 2D); per unit thickness,
// SI. Derivation: doc/scene.md section 1 (doc/derivations.md section 1 for equal disks).
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// The bridge between disk 1 (radius R1, contact angle theta1) and disk 2 (R2, theta2), their
/// surfaces `gap` apart (negative: overlap), meniscus radius r, surface tension Ts. The upper
/// meniscus centre O is D_i = sqrt(R_i^2 + r^2 + 2 R_i r cos theta_i) from centre C_i, at height
/// h above the line of centres; the filling angle psi_i is the polar angle at C_i of the contact
/// line. Force on each disk towards the other, F = Sm 2 R_i sin(psi_i) + 2 Ts sin(psi_i +
/// theta_i) = 2 Ts h / r (the same for i = 1, 2).
struct PendularBridgeForce {
  bool valid = false;   ///< a bridge with a positive neck (h > r) exists at this gap
  Real force = 0;       ///< attraction along the line of centres [N/m]; 0 when not valid
  Real height = 0;      ///< h, the meniscus centre's distance from the line of centres [m]
  Real filling1 = 0;    ///< psi_1 [rad]
  Real filling2 = 0;    ///< psi_2 [rad]
  Real ruptureGap = 0;  ///< the gap where the neck pinches (h = r) [m]
};

/// The closed-form bridge; no bridge (valid = false) for theta_i >= pi/2 on either disk, past
/// the rupture gap, or when the meniscus centre's foot leaves the segment between the centres.
PendularBridgeForce pendularBridge(Real R1, Real R2, Real theta1, Real theta2, Real gap, Real r,
                                   Real Ts);

/// The rupture gap sum_i [sqrt(R_i^2 + 2 R_i r cos theta_i) - R_i] (h = r), always below
/// r (cos theta1 + cos theta2) [m]; -inf when either theta_i >= pi/2.
Real pendularRuptureGap(Real R1, Real R2, Real theta1, Real theta2, Real r);

}  // namespace capnmm
