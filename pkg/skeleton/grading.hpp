// SPDX-License-Identifier: MIT
// grading.hpp: the grading of a finite set of grains (size at a mass fraction passing).
#pragma once

#include <vector>

#include "core/math.hpp"

namespace capnmm {

/// Area-equivalent diameter sqrt(4 A / pi) [m] of a grain of area A [m^2]: the grain size.
inline Real areaEquivalentDiameter(Real area) { return std::sqrt(4 * area / kPi); }

/// Size [m] at mass fraction passing p of grains of sizes `sizes` [m] (mass in proportion to
/// d^2). Grain k, in ascending order of size, stands at the middle of its mass step,
/// P_k = (mass of smaller grains + half its own) / total; between these points ln d is linear in
/// P; below the first and above the last, the smallest and largest size.
Real sizeAtMassPassing(std::vector<Real> sizes, Real p);

}  // namespace capnmm
