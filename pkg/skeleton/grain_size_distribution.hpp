// SPDX-License-Identifier: MIT
// grain_size_distribution.hpp: a target grading (mass fraction passing against grain size) and
// the number-weighted grain sizes that realise it.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "skeleton/seeded_random.hpp"

namespace capnmm {

/// Target grading: mass fraction passing P against grain size d [m], d the area-equivalent
/// diameter sqrt(4 A / pi) or a caliper width (SkeletonOptions::size; in 2D mass is density
/// times area). Stored as nodes (P, ln d), linear
/// in ln d between nodes (a straight line on the usual semi-log grading plot).
class GrainSizeDistribution {
 public:
  /// Log-normal by mass with median d50 [m] and uniformity cu = d60/d10 > 1, truncated at
  /// `truncation` standard deviations either side of the median and renormalised; its sigma is
  /// chosen so that the truncated curve has exactly d60/d10 = cu.
  static GrainSizeDistribution logNormal(Real d50, Real cu, Real truncation = 2.0);
  /// Tabulated passing curve: `sizes` [m] > 0 strictly increasing, `passing` non-decreasing from
  /// exactly 0 (first point) to exactly 1 (last point). Throws InputError naming "passing".
  static GrainSizeDistribution tabulated(const std::vector<Real>& sizes,
                                         const std::vector<Real>& passing);

  /// The curve with each size d mapped to factor * d50 * (d / d50)^stretch (factor, stretch > 0):
  /// d50 times factor, d60/d10 to the power stretch, the same mass fractions.
  GrainSizeDistribution stretched(Real factor, Real stretch) const;

  Real sizeAtPassing(Real p) const;  ///< d [m] at mass fraction passing p in [0, 1]
  Real passingAtSize(Real d) const;  ///< mass fraction passing at size d [m], in [0, 1]
  Real minSize() const;              ///< [m]
  Real maxSize() const;              ///< [m]
  /// Mean grain area by number [m^2]: pi/4 / E_mass[1/d^2]; solid area / this = grain count.
  Real meanGrainArea() const;
  /// Size [m] at number fraction u in [0, 1] (sizes drawn at uniform u follow the grading).
  Real sizeAtNumberFraction(Real u) const;
  /// n sizes [m] by stratified sampling of the number fraction (one draw in each of n equal
  /// strata, then shuffled), so that even a few hundred grains follow the grading closely.
  std::vector<Real> sampleSizes(std::size_t n, SeededRandom& rng) const;

 private:
  GrainSizeDistribution(std::vector<Real> passing, std::vector<Real> logSize);

  std::vector<Real> p_;       // mass fraction passing at the nodes (non-decreasing, 0 to 1)
  std::vector<Real> logd_;    // ln(d / 1 m) at the nodes (strictly increasing)
  std::vector<Real> number_;  // unnormalised number passing, integral of dP / d^2, at the nodes
};

}  // namespace capnmm
