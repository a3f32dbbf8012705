// SPDX-License-Identifier: MIT
// test_grain_size_distribution.cpp: the target gradings hold their defining sizes, and grains
// drawn by number reproduce the mass grading.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/grain_size_distribution.hpp"

namespace capnmm {
namespace {

TEST(GrainSizeDistribution, LogNormalHasItsD50AndUniformity) {
  for (Real cu : {1.3, 2.7, 6.0}) {
    const auto g = GrainSizeDistribution::logNormal(53e-6, cu);
    EXPECT_NEAR(g.sizeAtPassing(0.5), 53e-6, 1e-12);
    EXPECT_NEAR(g.sizeAtPassing(0.6) / g.sizeAtPassing(0.1), cu, 2e-5 * cu);  // node spacing
    EXPECT_NEAR(g.passingAtSize(g.sizeAtPassing(0.3)), 0.3, 1e-9);
  }
}

TEST(GrainSizeDistribution, TabulatedCurveIsLinearInLogSize) {
  const auto g = GrainSizeDistribution::tabulated({1e-5, 1e-4, 1e-3}, {0, 0.4, 1});
  EXPECT_NEAR(g.sizeAtPassing(0.2), std::sqrt(1e-5 * 1e-4), 1e-12);
  EXPECT_NEAR(g.passingAtSize(std::sqrt(1e-4 * 1e-3)), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(g.minSize(), 1e-5);
  EXPECT_DOUBLE_EQ(g.maxSize(), 1e-3);
}

TEST(GrainSizeDistribution, SampledGrainsFollowTheMassGradingAndMeanArea) {
  const auto g = GrainSizeDistribution::tabulated({2e-5, 4e-5, 8e-5, 1.6e-4}, {0, 0.2, 0.7, 1});
  SeededRandom rng(5);
  const std::size_t n = 20000;
  const auto d = g.sampleSizes(n, rng);
  Real area = 0;
  for (Real x : d) area += 0.25 * kPi * x * x;
  EXPECT_NEAR(area / n, g.meanGrainArea(), 1e-3 * g.meanGrainArea());
  for (Real p : {0.1, 0.3, 0.5, 0.6, 0.9})
    EXPECT_NEAR(sizeAtMassPassing(d, p) / g.sizeAtPassing(p), 1, 5e-3) << p;
}

TEST(GrainSizeDistribution, StretchedCurveScalesD50AndPowersTheUniformity) {
  const auto g = GrainSizeDistribution::logNormal(53e-6, 2.7);
  const auto scaled = g.stretched(1.3, 1), h = g.stretched(1.3, 1.2);
  for (Real p : {0.0, 0.1, 0.5, 0.6, 1.0})
    EXPECT_NEAR(scaled.sizeAtPassing(p), 1.3 * g.sizeAtPassing(p), 1e-12 * g.sizeAtPassing(p));
  EXPECT_NEAR(scaled.meanGrainArea(), 1.3 * 1.3 * g.meanGrainArea(), 1e-12 * g.meanGrainArea());
  EXPECT_NEAR(h.sizeAtPassing(0.5), 1.3 * 53e-6, 1e-15);
  const Real cu = g.sizeAtPassing(0.6) / g.sizeAtPassing(0.1);
  EXPECT_NEAR(h.sizeAtPassing(0.6) / h.sizeAtPassing(0.1), std::pow(cu, 1.2), 1e-12);
}

TEST(GrainSizeDistribution, BadCurvesAreRejectedNamingTheField) {
  EXPECT_THROW(GrainSizeDistribution::logNormal(-1, 2), InputError);
  EXPECT_THROW(GrainSizeDistribution::logNormal(1e-4, 1.0), InputError);
  EXPECT_THROW(GrainSizeDistribution::tabulated({1e-4, 1e-5}, {0, 1}), InputError);
  EXPECT_THROW(GrainSizeDistribution::tabulated({1e-5, 1e-4}, {0, 0.9}), InputError);
  try {
    GrainSizeDistribution::tabulated({1e-5, 2e-5, 3e-5}, {0, 0.6, 0.5});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("passing"), std::string::npos) << e.what();
  }
}

TEST(Grading, SizeAtPassingInterpolatesBetweenMassMidpoints) {
  // Two grains of equal mass: midpoints at P = 0.25 and 0.75.
  EXPECT_DOUBLE_EQ(sizeAtMassPassing({2.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(sizeAtMassPassing({1.0, 4.0}, 0.02), 1.0);  // masses 1 and 16: P0 = 1/34
  const Real p0 = 0.5 / 17, p1 = (1 + 8) / 17.0;
  EXPECT_NEAR(sizeAtMassPassing({4.0, 1.0}, 0.5 * (p0 + p1)), 2.0, 1e-12);
}

TEST(Grading, SizeAtPassingWithGivenMassesUsesThem) {
  // Sizes 2 and 1 with masses 1 and 3: midpoints (by size) at P = 1.5/4 and 3.5/4.
  const std::vector<Real> sizes{2.0, 1.0}, masses{1.0, 3.0};
  EXPECT_DOUBLE_EQ(sizeAtMassPassing(sizes, masses, 0.375), 1.0);
  EXPECT_NEAR(sizeAtMassPassing(sizes, masses, 0.625), std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(sizeAtMassPassing(sizes, masses, 0.95), 2.0);
  // Masses d^2 give the one-argument form.
  const std::vector<Real> d{3.0, 1.0, 2.0}, m{9.0, 1.0, 4.0};
  for (Real p : {0.1, 0.5, 0.6}) EXPECT_EQ(sizeAtMassPassing(d, m, p), sizeAtMassPassing(d, p));
}

}  // namespace
}  // namespace capnmm
