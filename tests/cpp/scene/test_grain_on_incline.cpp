// SPDX-License-Identifier: MIT
// A deformable NMM block on a fixed rigid floor with gravity tilted by beta (the same as a
// floor inclined by beta): it holds when tan(beta) < tan(phi) and otherwise slides with
// a = g (sin beta - cos beta tan phi) (Newton's law with Coulomb friction mu N, N = m g cos beta).
#include <gtest/gtest.h>

#include <cstdio>

#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3, kE = 1e8, kG = 9.81;

struct InclineRun {
  Real slip = 0;          // tangential centroid displacement over the measurement [m]
  Real acceleration = 0;  // from the centroid velocity over the measurement [m/s^2]
};

InclineRun runIncline(Real beta, Real phi) {
  Scene scene;
  // Down the slope is +x: gravity g (sin beta, -cos beta).
  scene.gravity = kG * Vec2(std::sin(beta), -std::cos(beta));
  scene.addBody(testing::wall(box({-2 * kA, -kA}, {20 * kA, 0}), kE, phi));
  const int g =
      scene.addBody(testing::grain(box({0, 0}, {kA, 0.6 * kA}), kE, 0.25, 2650, kA / 3, phi));
  auto integrator = testing::standardEngines(scene, 0.05 * kA / 3);
  // Settle the normal contact with the slope's tangential gravity switched off, then release.
  const Vec2 g0 = scene.gravity;
  scene.gravity = Vec2(0, g0.y());
  integrator->damping.localDamping = 0.5;
  scene.run(20000);
  integrator->damping.localDamping = 0;
  scene.gravity = g0;
  scene.run(20000);  // the shear springs load and the block starts sliding, if it does
  const Real t0 = scene.time;
  const Vec2 x0 = testing::centroidDisplacement(scene.body(g));
  const Vec2 v0 = testing::centroidVelocity(scene.body(g));
  scene.run(60000);
  InclineRun out;
  out.slip = testing::centroidDisplacement(scene.body(g)).x() - x0.x();
  out.acceleration = (testing::centroidVelocity(scene.body(g)).x() - v0.x()) / (scene.time - t0);
  std::printf("incline beta %.1f deg phi %.1f deg: slip %.3e m, a %.5e m/s^2 over %.3e s\n",
              beta * 180 / kPi, phi * 180 / kPi, out.slip, out.acceleration, scene.time - t0);
  return out;
}

TEST(GrainOnIncline, HoldsBelowTheFrictionAngle) {
  const Real phi = 30 * kPi / 180, beta = 20 * kPi / 180;
  const InclineRun r = runIncline(beta, phi);
  // At rest: the elastic creep of the shear springs is ~ m g sin(beta) / ks, far below 1e-3 a.
  EXPECT_LT(std::abs(r.slip), 1e-3 * kA);
  EXPECT_LT(std::abs(r.acceleration), 1e-2 * kG);
}

TEST(GrainOnIncline, SlidesAboveTheFrictionAngleWithCoulombAcceleration) {
  const Real phi = 20 * kPi / 180, beta = 35 * kPi / 180;
  const InclineRun r = runIncline(beta, phi);
  const Real expected = kG * (std::sin(beta) - std::cos(beta) * std::tan(phi));
  std::printf("incline: a / (g (sin b - cos b tan phi)) - 1 = %.2e\n",
              r.acceleration / expected - 1);
  EXPECT_NEAR(r.acceleration / expected, 1, 0.02);
}

}  // namespace
}  // namespace capnmm
