// SPDX-License-Identifier: MIT
// polar_decomposition.hpp: closed-form 2x2 polar decomposition F = R U (R a rotation, U symmetric
// positive definite), the kernel of the corotational element formulation.
#pragma once

#include <cmath>

#include "cover/simplex_integration.hpp"

namespace capnmm {

/// PolarDecomposition: F = R U with R a rotation and U = R^T F symmetric (dimensionless).
struct PolarDecomposition {
  Mat2 R = Mat2::Identity();  ///< rotation [-]
  Mat2 U = Mat2::Identity();  ///< right stretch, symmetric [-]
  /// The angle of R [rad], in (-pi, pi].
  Real angle() const { return std::atan2(R(1, 0), R(0, 0)); }
};

/// F = R U in closed form: R^T F is symmetric iff R = rot(a) with (cos a, sin a) parallel to
/// (F00 + F11, F10 - F01); the unit vector of that direction (no trigonometry) is the branch with
/// trace U = |(F00 + F11, F10 - F01)| >= 0, so U is positive definite whenever det F > 0 (an
/// uninverted element). R = I when both components vanish.
inline PolarDecomposition polarDecompose(const Mat2& F) {
  PolarDecomposition p;
  const Real s = F(1, 0) - F(0, 1), c = F(0, 0) + F(1, 1);
  const Real n = std::sqrt(c * c + s * s);
  if (n > 0) p.R << c / n, -s / n, s / n, c / n;
  p.U = p.R.transpose() * F;
  const Real off = 0.5 * (p.U(0, 1) + p.U(1, 0));  // symmetric up to round-off
  p.U(0, 1) = p.U(1, 0) = off;
  return p;
}

}  // namespace capnmm
