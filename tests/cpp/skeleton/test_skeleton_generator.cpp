// SPDX-License-Identifier: MIT
// test_skeleton_generator.cpp: skeletons of specimens A and B (0.55 x 0.6 mm, porosity 21 %,
// d50 = 0.053 mm, d60/d10 = 2.7 and 1.3) meet their targets (porosity within 1 percentage
// point, d50 within 5 %, d60/d10 within 10 %), are convex, inside the box, free of overlaps,
// and are reproducible from the seed.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "geometry/convex_polygon.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/skeleton_generator.hpp"

namespace capnmm {
namespace {

SkeletonOptions specimenBox(std::uint64_t seed) {
  SkeletonOptions o;
  o.width = 0.55e-3, o.height = 0.6e-3, o.porosity = 0.21, o.seed = seed;
  return o;
}

void expectValidSkeleton(const Skeleton& s, const SkeletonOptions& o) {
  std::vector<ConvexPolygon> polygons;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    polygons.emplace_back(s.grains[i], "grain");  // throws unless convex
    EXPECT_EQ(polygons.back().size(), s.grains[i].size()) << "collinear or repeated vertex";
    EXPECT_NEAR(areaEquivalentDiameter(polygons.back().area()), s.sizes[i], 1e-9 * s.sizes[i]);
    for (const Vec2& v : s.grains[i]) {
      EXPECT_GE(v.x(), 0);
      EXPECT_GE(v.y(), 0);
      EXPECT_LE(v.x(), o.width);
      EXPECT_LE(v.y(), o.height);
    }
  }
  for (std::size_t i = 0; i < polygons.size(); ++i)
    for (std::size_t j = i + 1; j < polygons.size(); ++j)
      EXPECT_EQ(intersectionArea(polygons[i], polygons[j]), 0) << i << " " << j;
}

struct Specimen {
  const char* name;
  Real cu;
};

TEST(SkeletonGenerator, SpecimensMeetPorosityAndGradingTargets) {
  for (const Specimen spec : {Specimen{"A", 2.7}, Specimen{"B", 1.3}}) {
    const auto grading = GrainSizeDistribution::logNormal(53e-6, spec.cu);
    const SkeletonOptions o = specimenBox(1);
    const Skeleton s = generateSkeleton(grading, o);
    SCOPED_TRACE(spec.name);
    EXPECT_NEAR(s.porosity, 0.21, 0.01);
    EXPECT_NEAR(s.d50 / 53e-6, 1, 0.05);
    EXPECT_NEAR(s.d60 / s.d10 / spec.cu, 1, 0.10);
    EXPECT_LT(s.cellAreaError, 1e-6);
    expectValidSkeleton(s, o);
  }
}

TEST(SkeletonGenerator, TabulatedGradingIsMet) {
  const auto grading =
      GrainSizeDistribution::tabulated({20e-6, 40e-6, 60e-6, 90e-6}, {0, 0.3, 0.8, 1});
  SkeletonOptions o = specimenBox(4);
  o.porosity = 0.3;
  const Skeleton s = generateSkeleton(grading, o);
  EXPECT_NEAR(s.porosity, 0.3, 0.01);
  EXPECT_NEAR(s.d50 / grading.sizeAtPassing(0.5), 1, 0.05);
  EXPECT_NEAR(s.d10 / grading.sizeAtPassing(0.1), 1, 0.10);
  expectValidSkeleton(s, o);
}

TEST(SkeletonGenerator, SameSeedSameSkeletonOtherSeedAnother) {
  const auto grading = GrainSizeDistribution::logNormal(53e-6, 2.7);
  SkeletonOptions o = specimenBox(9);
  const Skeleton a = generateSkeleton(grading, o), b = generateSkeleton(grading, o);
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t i = 0; i < a.grains.size(); ++i) EXPECT_EQ(a.grains[i], b.grains[i]);
  o.seed = 10;
  const Skeleton c = generateSkeleton(grading, o);
  EXPECT_NE(a.grains.front(), c.grains.front());
}

TEST(SkeletonGenerator, BadOptionsNameTheField) {
  const auto grading = GrainSizeDistribution::logNormal(53e-6, 2.7);
  const auto message = [&](SkeletonOptions o) {
    try {
      generateSkeleton(grading, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SkeletonOptions o = specimenBox(0);
  o.porosity = 1.2;
  EXPECT_EQ(message(o).rfind("porosity:", 0), 0u) << message(o);
  o = specimenBox(0), o.width = -1;
  EXPECT_EQ(message(o).rfind("width:", 0), 0u) << message(o);
  o = specimenBox(0), o.minEdge = 0.7;
  EXPECT_EQ(message(o).rfind("minEdge:", 0), 0u) << message(o);
  o = specimenBox(0), o.width = o.height = 0.1e-3;  // smaller than the largest grain allows
  EXPECT_EQ(message(o).rfind("width, height:", 0), 0u) << message(o);
}

}  // namespace
}  // namespace capnmm
