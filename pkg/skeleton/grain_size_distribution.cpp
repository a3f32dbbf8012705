// SPDX-License-Identifier: MIT
#include "skeleton/grain_size_distribution.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace capnmm {

namespace {

Real normalCdf(Real z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Inverse of normalCdf by bisection (to rounding; only used to set up a distribution).
Real normalQuantile(Real p) {
  Real lo = -40, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (normalCdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Integral of exp(-2 l) dP over a segment where l goes linearly from l0 to l1 while P goes up by
// dp: the number of grains (per unit mass and pi/4) in the segment.
Real segmentNumber(Real dp, Real l0, Real l1) {
  const Real dl = l1 - l0;
  if (std::abs(dl) < 1e-12) return dp * std::exp(-(l0 + l1));
  return dp * (std::exp(-2 * l0) - std::exp(-2 * l1)) / (2 * dl);
}

}  // namespace

GrainSizeDistribution::GrainSizeDistribution(std::vector<Real> passing, std::vector<Real> logSize)
    : p_(std::move(passing)), logd_(std::move(logSize)), number_(p_.size(), 0) {
  for (std::size_t k = 1; k < p_.size(); ++k)
    number_[k] = number_[k - 1] + segmentNumber(p_[k] - p_[k - 1], logd_[k - 1], logd_[k]);
}

GrainSizeDistribution GrainSizeDistribution::stretched(Real factor, Real stretch) const {
  const Real logD50 = std::log(sizeAtPassing(0.5));
  std::vector<Real> logSize = logd_;
  for (Real& l : logSize) l = std::log(factor) + logD50 + stretch * (l - logD50);
  return GrainSizeDistribution(p_, std::move(logSize));
}

GrainSizeDistribution GrainSizeDistribution::logNormal(Real d50, Real cu, Real truncation) {
  if (!(std::isfinite(d50) && d50 > 0)) throw inputError("d50: must be > 0 (got ", d50, ")");
  if (!(std::isfinite(cu) && cu > 1 && cu < 1e3))
    throw inputError("cu: must be in (1, 1000) (got ", cu, ")");
  if (!(std::isfinite(truncation) && truncation >= 1 && truncation <= 6))
    throw inputError("truncation: must be in [1, 6] (got ", truncation, ")");
  // Truncated curve: P = (Phi(z) - Phi(-t)) / (Phi(t) - Phi(-t)), ln d = ln d50 + sigma z.
  const Real lo = normalCdf(-truncation), span = normalCdf(truncation) - lo;
  const auto zAt = [&](Real p) { return normalQuantile(lo + p * span); };
  const Real sigma = std::log(cu) / (zAt(0.6) - zAt(0.1));
  const int nodes = 801;  // odd: the median is a node; d60/d10 is off by < 1e-5
  std::vector<Real> p(nodes), l(nodes);
  for (int k = 0; k < nodes; ++k) {
    const Real z = truncation * (2.0 * k / (nodes - 1) - 1);
    p[k] = std::clamp((normalCdf(z) - lo) / span, Real(0), Real(1));
    l[k] = std::log(d50) + sigma * z;
  }
  p.front() = 0, p.back() = 1, p[nodes / 2] = 0.5;
  return GrainSizeDistribution(std::move(p), std::move(l));
}

GrainSizeDistribution GrainSizeDistribution::tabulated(const std::vector<Real>& sizes,
                                                       const std::vector<Real>& passing) {
  if (sizes.size() != passing.size())
    throw inputError("passing: sizes and fractions differ in length (", sizes.size(), " and ",
                     passing.size(), ")");
  if (sizes.size() < 2)
    throw inputError("passing: needs at least 2 points (got ", sizes.size(), ")");
  std::vector<Real> l(sizes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (!(std::isfinite(sizes[k]) && sizes[k] > 0))
      throw inputError("passing: size ", k, " must be > 0 (got ", sizes[k], ")");
    if (!(std::isfinite(passing[k]) && passing[k] >= 0 && passing[k] <= 1))
      throw inputError("passing: fraction ", k, " must be in [0, 1] (got ", passing[k], ")");
    if (k > 0 && !(sizes[k] > sizes[k - 1]))
      throw inputError("passing: sizes must increase strictly (size ", k, " is ", sizes[k],
                       " after ", sizes[k - 1], ")");
    if (k > 0 && passing[k] < passing[k - 1])
      throw inputError("passing: fractions must not decrease (fraction ", k, " is ", passing[k],
                       " after ", passing[k - 1], ")");
    l[k] = std::log(sizes[k]);
  }
  if (passing.front() != 0 || passing.back() != 1)
    throw inputError("passing: fractions must run from 0 to 1 (got ", passing.front(), " to ",
                     passing.back(), ")");
  return GrainSizeDistribution(passing, std::move(l));
}

Real GrainSizeDistribution::sizeAtPassing(Real p) const {
  p = std::clamp(p, Real(0), Real(1));
  // First node with passing >= p; on a flat stretch of the curve this is its smallest size.
  const std::size_t k = std::lower_bound(p_.begin(), p_.end(), p) - p_.begin();
  if (k == 0) return std::exp(logd_.front());
  const Real t = (p - p_[k - 1]) / (p_[k] - p_[k - 1]);
  return std::exp(logd_[k - 1] + t * (logd_[k] - logd_[k - 1]));
}

Real GrainSizeDistribution::passingAtSize(Real d) const {
  if (!(d > 0)) return 0;
  const Real l = std::log(d);
  if (l <= logd_.front()) return 0;
  if (l >= logd_.back()) return 1;
  const std::size_t k = std::upper_bound(logd_.begin(), logd_.end(), l) - logd_.begin();
  const Real t = (l - logd_[k - 1]) / (logd_[k] - logd_[k - 1]);
  return p_[k - 1] + t * (p_[k] - p_[k - 1]);
}

Real GrainSizeDistribution::minSize() const { return std::exp(logd_.front()); }
Real GrainSizeDistribution::maxSize() const { return std::exp(logd_.back()); }

Real GrainSizeDistribution::meanGrainArea() const { return 0.25 * kPi / number_.back(); }

Real GrainSizeDistribution::sizeAtNumberFraction(Real u) const {
  const Real target = std::clamp(u, Real(0), Real(1)) * number_.back();
  std::size_t k = std::lower_bound(number_.begin(), number_.end(), target) - number_.begin();
  if (k == 0) return std::exp(logd_.front());
  k = std::min(k, number_.size() - 1);
  // Invert segmentNumber within segment k-1..k: ln d is linear in P there.
  const Real dp = p_[k] - p_[k - 1], l0 = logd_[k - 1], dl = logd_[k] - l0;
  const Real need = target - number_[k - 1];
  Real t;  // fraction of the segment's passing increment
  if (std::abs(dl) < 1e-12)
    t = need / (dp * std::exp(-2 * l0));
  else
    t = -std::log(std::max(1 - need * 2 * dl / (dp * std::exp(-2 * l0)), 1e-300)) / (2 * dl);
  return std::exp(l0 + std::clamp(t, Real(0), Real(1)) * dl);
}

std::vector<Real> GrainSizeDistribution::sampleSizes(std::size_t n, SeededRandom& rng) const {
  std::vector<Real> d(n);
  for (std::size_t k = 0; k < n; ++k)
    d[k] = sizeAtNumberFraction((static_cast<Real>(k) + rng.uniform()) / static_cast<Real>(n));
  // Fisher-Yates (std::shuffle's algorithm is not specified: results would differ by platform).
  for (std::size_t k = n; k > 1; --k) std::swap(d[k - 1], d[rng.index(k)]);
  return d;
}

}  // namespace capnmm
