// SPDX-License-Identifier: MIT
// The water and its forces do not depend on where the scene is, how it is turned or in which
// unit it is measured. Moving, turning or scaling every body and the domain changes only the
// round-off of the coordinates; on the study's kind of skeleton (grains that share faces
// exactly, faces on the walls, corners where three grains meet, parallel faces across gaps) that
// round-off used to decide which of two touching bodies a wetted face belonged to, where a gap's
// neck sat, whether two pores joined through a contact, whether a disk fitted in a pocket:
// shifts of 0.1 um changed Sr by up to 7 % and single grain forces by up to 45 % of the largest.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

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

// A similarity of the plane: p -> scale R(turn) p + shift.
struct Placement {
  std::string name;
  Vec2 shift{0, 0};  ///< [m]
  Real turn = 0;     ///< [rad]
  Real scale = 1;    ///< [-]
  Vec2 operator()(const Vec2& p) const { return scale * rotate(p, turn) + shift; }
};

struct Specimen {
  std::vector<CapillaryBody> bodies;
  CapillaryOptions options;
};

// A walled skeleton of the study's kind: grains touching along faces (contact cut), in a box of
// four walls, the domain the box's inside; everything placed by `place`.
Specimen walledSkeleton(int seed, Real cu, const Placement& place) {
  const Real d50 = 53e-6, width = cu < 2 ? 0.3e-3 : 0.45e-3, height = width;
  SkeletonOptions o;
  o.width = width, o.height = height, o.porosity = 0.21 + 0.02 * (seed % 3);
  o.seed = static_cast<std::uint64_t>(seed);
  const Skeleton sk = generateSkeleton(GrainSizeDistribution::logNormal(d50, cu), o);
  auto placed = [&](std::vector<Vec2> ring) {
    for (Vec2& p : ring) p = place(p);
    return ring;
  };
  Specimen s;
  for (const auto& g : sk.grains) s.bodies.push_back(polygonBody(placed(g), 0, "grain"));
  const Real t = 0.3 * width, wall = 20 * kPi / 180;
  s.bodies.push_back(
      polygonBody(placed(scene::squareRing(-t, -t, width + t, 0)), wall, "floor", true));
  s.bodies.push_back(polygonBody(placed(scene::squareRing(-t, 0, 0, height)), wall, "left", true));
  s.bodies.push_back(
      polygonBody(placed(scene::squareRing(width, 0, width + t, height)), wall, "right", true));
  s.bodies.push_back(
      polygonBody(placed(scene::squareRing(0, height, width, height + t)), wall, "lid", true));
  s.options.contactTolerance = 1e-6 * d50 * place.scale;
  s.options.domain = placed(scene::squareRing(0, 0, width, height));
  return s;
}

TEST(PlacementInvariance, WaterAndForcesOnFaceSharingSkeletonsDoNotDependOnWhereTheyAre) {
  const Real d50 = 53e-6;
  const std::vector<Placement> placements = {
      {"shift 0.1 um", Vec2(1e-7, 3e-7)},
      {"shift of a grain", Vec2(0.37 * d50, -1.9 * d50)},
      {"shift of millimetres", Vec2(2e-3, -5e-3)},
      {"shift of metres", Vec2(1.0, 2.0)},
      {"turn 0.3 rad", Vec2(0, 0), 0.3},
      {"quarter turn", Vec2(0, 0), kPi / 2},
      {"in mm", Vec2(0, 0), 0, 1e3},
      {"in km", Vec2(0, 0), 0, 1e-3},
  };
  int solves = 0;
  Real worstForce = 0, worstSaturation = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const Real cu = seed % 2 ? 1.3 : 2.7;
    const Specimen home = walledSkeleton(seed, cu, Placement{"home"});
    const CapillarySolver atHome(home.bodies, home.options);
    for (Real r : {0.08 * d50, 0.12 * d50, 0.17 * d50, 0.25 * d50}) {
      const CapillaryResult ref = atHome.solveRadius(r);
      Real largest = 0;
      for (const auto& b : ref.bodies) largest = std::max(largest, b.force.norm());
      for (const Placement& place : placements) {
        const Specimen away = walledSkeleton(seed, cu, place);
        const CapillaryResult res =
            CapillarySolver(away.bodies, away.options).solveRadius(r * place.scale);
        ++solves;
        const std::string what = "seed " + std::to_string(seed) + ", r = " +
                                 std::to_string(r / d50) + " d50, " + place.name;
        EXPECT_EQ(res.nMenisci, ref.nMenisci) << what;
        ASSERT_TRUE(res.saturation && ref.saturation) << what;
        const Real dSr = std::abs(*res.saturation - *ref.saturation);
        EXPECT_LE(dSr, kInvariance) << what;
        worstSaturation = std::max(worstSaturation, dSr);
        ASSERT_EQ(res.bodies.size(), ref.bodies.size());
        // Forces per unit thickness do not scale (Sm r = Ts); they turn with the scene.
        for (std::size_t k = 0; k < ref.bodies.size(); ++k) {
          const Vec2 back = rotate(res.bodies[k].force, -place.turn);
          const Real change = (back - ref.bodies[k].force).norm() / largest;
          EXPECT_LE(change, kInvariance) << what << ", body " << k;
          worstForce = std::max(worstForce, change);
        }
      }
    }
  }
  std::printf("%d placed solves: worst body force change %.2e of the largest, worst Sr change "
              "%.2e\n",
              solves, worstForce, worstSaturation);
}

}  // namespace
}  // namespace capnmm
