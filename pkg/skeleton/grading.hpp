// SPDX-License-Identifier: MIT
// grading.hpp: the grading of a finite set of grains (size at a mass fraction passing).
#pragma once

#include <vector>

#include "core/math.hpp"

namespace capnmm {

/// Area-equivalent diameter sqrt(4 A / pi) [m] of a grain of area A [m^2]: the default size.
inline Real areaEquivalentDiameter(Real area) { return std::sqrt(4 * area / kPi); }

/// Which length of a grain its size (and a grading) refers to.
enum class GrainSizeMeasure {
  Area,      ///< area-equivalent diameter sqrt(4 A / pi)
  FeretMax,  ///< largest caliper width: the longest distance between two vertices
  FeretMin,  ///< smallest caliper width: the narrowest slot the grain passes through
};

/// Size [m] of the convex grain `ring` (anticlockwise vertices [m]) in `measure`.
Real grainSize(const std::vector<Vec2>& ring, GrainSizeMeasure measure);

/// Size [m] at mass fraction passing p of grains of sizes `sizes` [m] (mass in proportion to
/// d^2). Grain k, in ascending order of size, stands at the middle of its mass step,
/// P_k = (mass of smaller grains + half its own) / total; between these points ln d is linear in
/// P; below the first and above the last, the smallest and largest size.
Real sizeAtMassPassing(std::vector<Real> sizes, Real p);

/// The same with each grain's mass given (`masses`, one per size, > 0): for sizes that are not
/// area-equivalent, whose squares are not in proportion to the mass.
Real sizeAtMassPassing(const std::vector<Real>& sizes, const std::vector<Real>& masses, Real p);

}  // namespace capnmm
