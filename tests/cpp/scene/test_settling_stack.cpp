// SPDX-License-Identifier: MIT
// Grains settling under gravity in a box with frictionless side walls come to rest with the
// floor carrying their whole weight (no wall friction, so no Janssen arching onto the sides).
#include <gtest/gtest.h>

#include <cstdio>

#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3;    // grain size [m]
constexpr Real kE = 1e8;     // Young's modulus of grains and walls [Pa]
constexpr Real kRho = 2650;  // grain density [kg/m^3]
constexpr Real kG = 9.81;    // [m/s^2]

// Settles the stack (with the time step `stepFactor` times the automatic one, by selective
// density scaling, if > 1) and checks equilibrium and the floor reaction; returns the steps.
long settle(Real stepFactor) {
  Scene scene;
  scene.gravity = Vec2(0, -kG);
  const Real h = kA / 3, gap = 1e-3 * kA, phi = 0.5;  // grain-grain friction tan 0.55
  // Floor and two frictionless side walls 3.2 a apart.
  const int floor = scene.addBody(testing::wall(box({-kA, -kA}, {4.2 * kA, 0}), kE, 0));
  scene.addBody(testing::wall(box({-kA, 0}, {0, 4 * kA}), kE, 0));
  scene.addBody(testing::wall(box({3.2 * kA, 0}, {4.2 * kA, 4 * kA}), kE, 0));
  // Three square grains on the floor, two on top in the hollows (a pentagon and a hexagon), so
  // the contacts are angle-edge and edge-edge, not a single column.
  Real weight = 0;
  for (int i = 0; i < 3; ++i) {
    const Real x0 = 0.05 * kA + i * 1.05 * kA;
    auto b = testing::grain(box({x0, gap}, {x0 + kA, gap + kA}), kE, 0.25, kRho, h, phi);
    weight += b->mass() * kG;
    scene.addBody(b);
  }
  const std::vector<std::vector<Vec2>> upper = {{{0.6 * kA, 1.1 * kA},
                                                 {1.5 * kA, 1.1 * kA},
                                                 {1.6 * kA, 1.7 * kA},
                                                 {1.05 * kA, 2.1 * kA},
                                                 {0.5 * kA, 1.7 * kA}},
                                                {{1.7 * kA, 1.1 * kA},
                                                 {2.6 * kA, 1.1 * kA},
                                                 {2.8 * kA, 1.6 * kA},
                                                 {2.5 * kA, 2.0 * kA},
                                                 {1.9 * kA, 2.0 * kA},
                                                 {1.6 * kA, 1.6 * kA}}};
  for (const auto& v : upper) {
    auto b = testing::grain(ConvexPolygon(v, "upper"), kE, 0.25, kRho, h, phi);
    weight += b->mass() * kG;
    scene.addBody(b);
  }
  auto integrator = testing::standardEngines(scene, 0.05 * h);
  integrator->damping.localDamping = 0.3;
  if (stepFactor > 1) scene.scaleDensityForTimeStep(stepFactor * scene.timeStep());

  long steps = 0;
  const long maxSteps = 400000;
  while (steps < maxSteps) {
    scene.run(1000);
    steps += 1000;
    // At 1e-3 a passing swing could stop the run with the floor 0.55 % off the weight (seen
    // after a round-off change); at 2e-4 the stack is at rest (a few thousand steps later).
    if (steps > 5000 && scene.unbalancedForce < 2e-4) break;
  }
  // The force on the floor is the grains' push; its reaction on them is upward.
  const Real reaction = -scene.body(floor).rigid().force.y();
  std::printf(
      "settling stack (dt x %.0f): %ld steps (dt %.3e s, %.3f s simulated), unbalanced %.2e, %zu "
      "contacts, "
      "floor reaction %.6e N/m, weight %.6e N/m, ratio - 1 = %.2e\n",
      stepFactor, steps, scene.timeStep(), scene.time, scene.unbalancedForce,
      scene.interactions.geoms.size(), reaction, weight, reaction / weight - 1);
  EXPECT_LT(scene.unbalancedForce, 2e-4);
  EXPECT_NEAR(reaction / weight, 1, 2e-3);
  // The upper grains rest on the lower ones: they are above the first row.
  for (int id = 6; id < 8; ++id) EXPECT_GT(scene.body(id).bound().lo.y(), 0.9 * kA);
  return steps;
}

TEST(SettlingStack, ReachesEquilibriumWithTheFloorCarryingTheWeight) { settle(1); }

// Selective density scaling (inertia added to the light rim patches only, weight unchanged)
// allows a 3x larger step: the same equilibrium in fewer steps (measured 76 000 against
// 188 000).
TEST(SettlingStack, DensityScalingReachesTheSameEquilibriumInFewerSteps) {
  EXPECT_LT(settle(3), 0.6 * settle(1));
}

}  // namespace
}  // namespace capnmm
