// SPDX-License-Identifier: MIT
#include "contact/pendular_bridge.hpp"

#include <cmath>
#include <limits>

namespace capnmm {

Real pendularRuptureGap(Real R1, Real R2, Real theta1, Real theta2, Real r) {
  if (!(theta1 < kPi / 2) || !(theta2 < kPi / 2)) return -std::numeric_limits<Real>::infinity();
  const Real c1 = std::cos(theta1), c2 = std::cos(theta2);
  // At the pinch h = r: the foot of O is sqrt(D_i^2 - r^2) from C_i, and the feet coincide.
  return std::sqrt(R1 * R1 + 2 * R1 * r * c1) - R1 + std::sqrt(R2 * R2 + 2 * R2 * r * c2) - R2;
}

PendularBridgeForce pendularBridge(Real R1, Real R2, Real theta1, Real theta2, Real gap, Real r,
                                   Real Ts) {
  PendularBridgeForce b;
  b.ruptureGap = pendularRuptureGap(R1, R2, theta1, theta2, r);
  if (!(gap <= b.ruptureGap)) return b;
  const Real L = R1 + R2 + gap;  // centre distance
  const Real D1sq = R1 * R1 + r * r + 2 * R1 * r * std::cos(theta1);
  const Real D2sq = R2 * R2 + r * r + 2 * R2 * r * std::cos(theta2);
  // Triangle C1 C2 O: foot of O at x1 from C1 and x2 = L - x1 from C2.
  const Real x1 = (L * L + D1sq - D2sq) / (2 * L), x2 = L - x1;
  if (!(x1 > 0 && x2 > 0)) return b;
  const Real h = std::sqrt(std::max(Real(0), D1sq - x1 * x1));
  if (!(h > r)) return b;
  // psi_i = (angle of O at C_i) - (angle between C_i P_i and C_i O).
  b.filling1 = std::atan2(h, x1) - std::atan2(r * std::sin(theta1), R1 + r * std::cos(theta1));
  b.filling2 = std::atan2(h, x2) - std::atan2(r * std::sin(theta2), R2 + r * std::cos(theta2));
  if (!(b.filling1 > 0 && b.filling2 > 0)) return b;
  b.valid = true;
  b.height = h;
  // Suction on the wetted arc's chord plus the tension at its two contact lines (disk 1).
  b.force = Ts / r * 2 * R1 * std::sin(b.filling1) + 2 * Ts * std::sin(b.filling1 + theta1);
  return b;
}

}  // namespace capnmm
