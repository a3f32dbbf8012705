// SPDX-License-Identifier: MIT
// test_skeleton_generator.cpp: skeletons of specimens A and B (0.55 x 0.6 mm, porosity 21 %,
// d50 = 0.053 mm, d60/d10 = 2.7 and 1.3) meet their targets (porosity within 1 percentage
// point, d50 within 5 %, d60/d10 within 10 %), are convex, inside the box, free of overlaps,
// and are reproducible from the seed. The default contact cut leaves neighbours touching along
// collinear segments (coordination number >= 2.6 for A, >= 3 for B); the shrink cut leaves
// every pair a gap. With a caliper size (FeretMax, FeretMin) the grading is met in that measure
// and FeretMax gives more grains than the area-equivalent size.
#include <gtest/gtest.h>

#include <limits>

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

// Size of grain v in `measure`, from the geometry helpers.
Real sizeOf(const std::vector<Vec2>& v, GrainSizeMeasure measure) {
  if (measure == GrainSizeMeasure::FeretMax) return feretMax(v);
  if (measure == GrainSizeMeasure::FeretMin) return feretMin(v);
  return areaEquivalentDiameter(signedArea(v));
}

void expectValidSkeleton(const Skeleton& s, const SkeletonOptions& o) {
  std::vector<ConvexPolygon> polygons;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    polygons.emplace_back(s.grains[i], "grain");  // throws unless convex
    EXPECT_EQ(polygons.back().size(), s.grains[i].size()) << "collinear or repeated vertex";
    EXPECT_NEAR(sizeOf(s.grains[i], o.size), s.sizes[i], 1e-9 * s.sizes[i]);
    for (const Vec2& v : s.grains[i]) {
      EXPECT_GE(v.x(), 0);
      EXPECT_GE(v.y(), 0);
      EXPECT_LE(v.x(), o.width);
      EXPECT_LE(v.y(), o.height);
    }
  }
  // Touching grains share a segment up to round-off: their intersection is a sliver at most
  // (up to 2e-13 of the smaller grains of a caliper grading).
  for (std::size_t i = 0; i < polygons.size(); ++i)
    for (std::size_t j = i + 1; j < polygons.size(); ++j)
      EXPECT_LE(intersectionArea(polygons[i], polygons[j]), 1e-12 * polygons[i].area())
          << i << " " << j;
}

// Length of the segment along which edges of a and b lie on one line (within tol) facing each
// other, zero if there is none.
Real touchingLength(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Real tol) {
  Real best = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec2 p = a[k], u = (a[(k + 1) % a.size()] - p).normalized();
    const Real length = (a[(k + 1) % a.size()] - p).norm();
    for (std::size_t m = 0; m < b.size(); ++m) {
      const Vec2 &q0 = b[m], &q1 = b[(m + 1) % b.size()];
      if (std::abs(cross(u, q0 - p)) > tol || std::abs(cross(u, q1 - p)) > tol) continue;
      if ((q1 - q0).dot(u) >= 0) continue;  // same direction: not facing
      const Real t0 = (q1 - p).dot(u), t1 = (q0 - p).dot(u);
      best = std::max(best, std::min(length, t1) - std::max(Real(0), t0));
    }
  }
  return best;
}

// Smallest distance between two convex polygons that do not overlap.
Real gapBetween(const ConvexPolygon& a, const ConvexPolygon& b) {
  Real gap = std::numeric_limits<Real>::infinity();
  for (const Vec2& v : a.vertices()) gap = std::min(gap, b.signedDistance(v));
  for (const Vec2& v : b.vertices()) gap = std::min(gap, a.signedDistance(v));
  return gap;
}

struct Specimen {
  const char* name;
  Real cu;
  Real coordination;  ///< least mean contacts per grain (seeds 1-20: 2.72-2.96 A, 3.06-3.27 B)
};

TEST(SkeletonGenerator, SpecimensMeetPorosityAndGradingTargets) {
  for (const Specimen spec : {Specimen{"A", 2.7, 2.6}, Specimen{"B", 1.3, 3.0}}) {
    const auto grading = GrainSizeDistribution::logNormal(53e-6, spec.cu);
    const SkeletonOptions o = specimenBox(1);
    const Skeleton s = generateSkeleton(grading, o);
    SCOPED_TRACE(spec.name);
    EXPECT_NEAR(s.porosity, 0.21, 1e-9);  // exact: every grain has its target area
    EXPECT_NEAR(s.d50 / 53e-6, 1, 0.05);
    EXPECT_NEAR(s.d60 / s.d10 / spec.cu, 1, 0.10);
    EXPECT_LT(s.cellAreaError, 1e-6);
    expectValidSkeleton(s, o);
  }
}

// The grading is met in the caliper measure (d50 within 5 %, cu within 10 %, mass = area);
// a grain's largest caliper width exceeds its area-equivalent diameter (isodiametric
// inequality: a plane set of diameter D has area at most pi D^2 / 4, equal only for a disk), so
// for the same grading the grains are smaller and more numerous.
TEST(SkeletonGenerator, CaliperSizeGradingIsMetInItsMeasure) {
  for (const Specimen spec : {Specimen{"A", 2.7, 2.6}, Specimen{"B", 1.3, 3.0}}) {
    const auto grading = GrainSizeDistribution::logNormal(53e-6, spec.cu);
    const std::size_t byArea = generateSkeleton(grading, specimenBox(1)).grains.size();
    for (const GrainSizeMeasure measure :
         {GrainSizeMeasure::FeretMax, GrainSizeMeasure::FeretMin}) {
      SkeletonOptions o = specimenBox(1);
      o.size = measure;
      const Skeleton s = generateSkeleton(grading, o);
      SCOPED_TRACE(std::string(spec.name) +
                   (measure == GrainSizeMeasure::FeretMax ? " max" : " min"));
      EXPECT_NEAR(s.porosity, 0.21, 1e-9);
      std::vector<Real> areas;
      for (const auto& g : s.grains) areas.push_back(signedArea(g));
      EXPECT_EQ(sizeAtMassPassing(s.sizes, areas, 0.5), s.d50);
      EXPECT_NEAR(s.d50 / 53e-6, 1, 0.05);
      EXPECT_NEAR(s.d60 / s.d10 / spec.cu, 1, 0.10);
      EXPECT_LE(s.passes, 8);
      expectValidSkeleton(s, o);
      if (measure == GrainSizeMeasure::FeretMax) EXPECT_GT(s.grains.size(), byArea);
    }
  }
}

TEST(SkeletonGenerator, CaliperSizeSkeletonIsReproducible) {
  const auto grading = GrainSizeDistribution::logNormal(53e-6, 2.7);
  SkeletonOptions o = specimenBox(9);
  o.size = GrainSizeMeasure::FeretMin;
  const Skeleton a = generateSkeleton(grading, o), b = generateSkeleton(grading, o);
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t i = 0; i < a.grains.size(); ++i) EXPECT_EQ(a.grains[i], b.grains[i]);
  EXPECT_EQ(a.d50, b.d50);
  o.seed = 10;
  EXPECT_NE(generateSkeleton(grading, o).grains.front(), a.grains.front());
}

TEST(SkeletonGenerator, ContactCutGrainsTouchAlongCollinearSegments) {
  for (const Specimen spec : {Specimen{"A", 2.7, 2.6}, Specimen{"B", 1.3, 3.0}}) {
    const auto grading = GrainSizeDistribution::logNormal(53e-6, spec.cu);
    const Skeleton s = generateSkeleton(grading, specimenBox(2));
    SCOPED_TRACE(spec.name);
    const Real coordination = 2.0 * s.contacts.size() / s.grains.size();
    EXPECT_GE(coordination, spec.coordination);
    // Every listed contact is a segment of that length on which both grains' edges lie, facing
    // each other (zero gap); every such segment longer than 1e-9 d is listed.
    std::vector<std::vector<Real>> listed(s.grains.size(), std::vector<Real>(s.grains.size(), 0));
    for (const GrainContact& c : s.contacts) {
      ASSERT_LT(c.first, c.second);
      listed[c.first][c.second] = c.length;
    }
    for (std::size_t i = 0; i < s.grains.size(); ++i)
      for (std::size_t j = i + 1; j < s.grains.size(); ++j) {
        const Real d = std::min(s.sizes[i], s.sizes[j]);
        const Real touching = touchingLength(s.grains[i], s.grains[j], 1e-12 * d);
        if (listed[i][j] > 0)
          EXPECT_NEAR(touching, listed[i][j], 1e-9 * d) << i << " " << j;
        else
          EXPECT_LT(touching, 1e-9 * d) << i << " " << j;
      }
  }
}

TEST(SkeletonGenerator, ShrinkCutLeavesGapsAndNoContacts) {
  const auto grading = GrainSizeDistribution::logNormal(53e-6, 2.7);
  SkeletonOptions o = specimenBox(2);
  o.cut = GrainCut::Shrink;
  const Skeleton s = generateSkeleton(grading, o);
  EXPECT_NEAR(s.porosity, 0.21, 1e-9);
  EXPECT_TRUE(s.contacts.empty());
  expectValidSkeleton(s, o);
  std::vector<ConvexPolygon> polygons;
  for (const auto& g : s.grains) polygons.emplace_back(g, "grain");
  Real smallest = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < polygons.size(); ++i)
    for (std::size_t j = i + 1; j < polygons.size(); ++j)
      smallest = std::min(smallest,
                          gapBetween(polygons[i], polygons[j]) / std::min(s.sizes[i], s.sizes[j]));
  EXPECT_GT(smallest, 0.01);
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
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t k = 0; k < a.contacts.size(); ++k)
    EXPECT_EQ(a.contacts[k].length, b.contacts[k].length);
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
  o = specimenBox(0), o.maxContacts = 0;
  EXPECT_EQ(message(o).rfind("maxContacts:", 0), 0u) << message(o);
  o = specimenBox(0), o.size = static_cast<GrainSizeMeasure>(7);
  EXPECT_EQ(message(o).rfind("size:", 0), 0u) << message(o);
  o = specimenBox(0), o.width = o.height = 0.1e-3;  // smaller than the largest grain allows
  EXPECT_EQ(message(o).rfind("width, height:", 0), 0u) << message(o);
}

}  // namespace
}  // namespace capnmm
