// SPDX-License-Identifier: MIT
// root_finder.hpp: bracketed, safeguarded root finding (Brent's method) for the
// volume-controlled capillary solve.
#pragma once

#include <cmath>
#include <utility>

#include "core/math.hpp"

namespace capnmm {

/// Outcome of a root search.
struct RootResult {
  Real x = 0;           ///< best abscissa found
  Real fx = 0;          ///< f(x)
  Real xOther = 0;      ///< the final bracket's other end (f of the other sign, or x itself)
  Real fxOther = 0;     ///< f(xOther)
  int evaluations = 0;  ///< calls of f (bracketing included)
  bool bracketed = false;
};

/// Brent's method on [a, b] with f(a), f(b) of opposite signs (or one of them zero); stops when
/// |f| <= fTol or the bracket is narrower than xTol (where f jumps across the root). Never
/// leaves the bracket.
template <class F>
RootResult brent(F&& f, Real a, Real fa, Real b, Real fb, Real xTol, Real fTol,
                 int maxIterations = 200) {
  RootResult out;
  out.bracketed = true;
  if (fa == 0) return {a, fa, a, fa, 0, true};
  if (fb == 0) return {b, fb, b, fb, 0, true};
  Real c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < maxIterations; ++it) {
    if ((fb > 0) == (fc > 0)) c = a, fc = fa, d = e = b - a;
    if (std::abs(fc) < std::abs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const Real tol = 0.5 * xTol;
    const Real m = 0.5 * (c - b);
    if (std::abs(m) <= tol || std::abs(fb) <= fTol) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Inverse quadratic (or secant) step, accepted only if it stays well inside the bracket.
      Real p, q;
      const Real s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const Real qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m, e = m;
      }
    } else {
      d = m, e = m;
    }
    a = b, fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    ++out.evaluations;
  }
  // Return the end of the final bracket with the smaller residual.
  if (std::abs(fc) < std::abs(fb)) return {c, fc, b, fb, out.evaluations, true};
  return {b, fb, c, fc, out.evaluations, true};
}

}  // namespace capnmm
