// SPDX-License-Identifier: MIT
// polar_decomposition.hpp: closed-form 2x2 polar decomposition F = R U (R a rotation, U symmetric
// positive definite), the kernel of the corotational element formulation.
#pragma once

#include <cmath>

#include "cover/simplex_integration.hpp"

namespace capnmm {

/// PolarDecomposition: F = R U with R = rot(angle) and U = R^T F symmetric (dimensionless).
struct PolarDecomposition {
  Real angle = 0;             ///< rotation angle of R [rad], in (-pi, pi]
  Mat2 R = Mat2::Identity();  ///< rotation [-]
  Mat2 U = Mat2::Identity();  ///< right stretch, symmetric [-]
};

/// F = R U in closed form: R^T F is symmetric iff tan(angle) = (F10 - F01) / (F00 + F11); atan2
/// picks the branch with trace U = |(F00 + F11, F10 - F01)| >= 0, so U is positive definite
/// whenever det F > 0 (an uninverted element).
inline PolarDecomposition polarDecompose(const Mat2& F) {
  PolarDecomposition p;
  const Real s = F(1, 0) - F(0, 1), c = F(0, 0) + F(1, 1);
  p.angle = (s == 0 && c == 0) ? 0 : std::atan2(s, c);
  const Real cs = std::cos(p.angle), sn = std::sin(p.angle);
  p.R << cs, -sn, sn, cs;
  p.U = p.R.transpose() * F;
  const Real off = 0.5 * (p.U(0, 1) + p.U(1, 0));  // symmetric up to round-off
  p.U(0, 1) = p.U(1, 0) = off;
  return p;
}

}  // namespace capnmm
