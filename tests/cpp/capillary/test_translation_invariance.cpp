// SPDX-License-Identifier: MIT
// The water and its forces do not depend on where the scene is. Moving every body and the
// domain by the same vector changes only the round-off of the coordinates; on the study's kind
// of skeleton (grains that share faces exactly, faces on the walls, corners where three grains
// meet) that round-off used to decide which of two touching bodies a wetted face belonged to,
// where a gap's neck sat, whether two pores joined through a contact, whether a disk fitted in
// a pocket: shifts of 0.1 um changed Sr by up to 7 % and single grain forces by up to 45 % of
// the largest.
#include <gtest/gtest.h>

#include <cstdio>

#include "capillary/capillary_solver.hpp"
#include "scenes.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/skeleton_generator.hpp"

namespace capnmm {
namespace {

using scene::polygonBody;

// Bound on the change of a body's force (relative to the largest body force) and of Sr: the
// coordinates' round-off (1e-16 of them) amplified by the geometry, far below any physical
// change.
constexpr Real kInvariance = 1e-9;

struct Specimen {
  std::vector<CapillaryBody> bodies;
  CapillaryOptions options;
};

// A walled skeleton of the study's kind: grains touching along faces (contact cut), in a box of
// four walls, the domain the box's inside; everything moved by `shift`.
Specimen walledSkeleton(int seed, Real cu, const Vec2& shift) {
  const Real d50 = 53e-6, width = cu < 2 ? 0.3e-3 : 0.45e-3, height = width;
  SkeletonOptions o;
  o.width = width, o.height = height, o.porosity = 0.21 + 0.02 * (seed % 3);
  o.seed = static_cast<std::uint64_t>(seed);
  const Skeleton sk = generateSkeleton(GrainSizeDistribution::logNormal(d50, cu), o);
  auto moved = [&](std::vector<Vec2> ring) {
    for (Vec2& p : ring) p += shift;
    return ring;
  };
  Specimen s;
  for (const auto& g : sk.grains) s.bodies.push_back(polygonBody(moved(g), 0, "grain"));
  const Real t = 0.3 * width, wall = 20 * kPi / 180;
  s.bodies.push_back(polygonBody(moved(scene::squareRing(-t, -t, width + t, 0)), wall, "floor", true));
  s.bodies.push_back(polygonBody(moved(scene::squareRing(-t, 0, 0, height)), wall, "left", true));
  s.bodies.push_back(
      polygonBody(moved(scene::squareRing(width, 0, width + t, height)), wall, "right", true));
  s.bodies.push_back(
      polygonBody(moved(scene::squareRing(0, height, width, height + t)), wall, "lid", true));
  s.options.contactTolerance = 1e-6 * d50;
  s.options.domain = moved(scene::squareRing(0, 0, width, height));
  return s;
}

TEST(TranslationInvariance, WaterAndForcesOnFaceSharingSkeletonsDoNotDependOnWhereTheyAre) {
  const Real d50 = 53e-6;
  const Vec2 shifts[] = {Vec2(1e-7, 3e-7), Vec2(0.37 * d50, -1.9 * d50), Vec2(2e-3, -5e-3)};
  int solves = 0;
  Real worstForce = 0, worstSaturation = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const Real cu = seed % 2 ? 1.3 : 2.7;
    const Specimen home = walledSkeleton(seed, cu, Vec2(0, 0));
    const CapillarySolver atHome(home.bodies, home.options);
    for (Real r : {0.08 * d50, 0.12 * d50, 0.17 * d50, 0.25 * d50}) {
      const CapillaryResult ref = atHome.solveRadius(r);
      Real largest = 0;
      for (const auto& b : ref.bodies) largest = std::max(largest, b.force.norm());
      for (const Vec2& shift : shifts) {
        const Specimen away = walledSkeleton(seed, cu, shift);
        const CapillaryResult res = CapillarySolver(away.bodies, away.options).solveRadius(r);
        ++solves;
        const std::string what = "seed " + std::to_string(seed) + ", r = " +
                                 std::to_string(r / d50) + " d50, shift (" +
                                 std::to_string(shift.x()) + ", " + std::to_string(shift.y()) + ")";
        EXPECT_EQ(res.nMenisci, ref.nMenisci) << what;
        ASSERT_TRUE(res.saturation && ref.saturation) << what;
        const Real dSr = std::abs(*res.saturation - *ref.saturation);
        EXPECT_LE(dSr, kInvariance) << what;
        worstSaturation = std::max(worstSaturation, dSr);
        ASSERT_EQ(res.bodies.size(), ref.bodies.size());
        for (std::size_t k = 0; k < ref.bodies.size(); ++k) {
          const Real change = (res.bodies[k].force - ref.bodies[k].force).norm() / largest;
          EXPECT_LE(change, kInvariance) << what << ", body " << k;
          worstForce = std::max(worstForce, change);
        }
      }
    }
  }
  std::printf("%d shifted solves: worst body force change %.2e of the largest, worst Sr change "
              "%.2e\n",
              solves, worstForce, worstSaturation);
}

}  // namespace
}  // namespace capnmm
