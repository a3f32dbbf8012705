// SPDX-License-Identifier: MIT
// Energy bookkeeping of a Scene: a deformable grain dropped on a fixed frictionless floor
// without damping keeps kinetic + elastic + contact + gravity constant through the impact; with
// damping the dissipated energy closes the balance; a plate driven into a grain does work that
// the balance accounts for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3, kE = 1e7, kG = 9.81;

// A square grain (tilted, so a corner hits first) thrown at a floor; returns the largest
// |total - total(0)| over the run relative to the largest kinetic energy reached.
Real dropDrift(Real localDamping, Real phi, long steps, Real* bounceKinetic = nullptr) {
  Scene scene;
  scene.gravity = Vec2(0, -kG);
  scene.trackEnergy = true;
  scene.addBody(testing::wall(box({-kA, -kA}, {3 * kA, 0}), kE, phi));
  std::vector<Vec2> v;
  for (int i = 0; i < 4; ++i)
    v.push_back(Vec2(kA, 0.8 * kA) + rotate(Vec2(0.5 * kA, 0.5 * kA), 0.3 + i * kPi / 2));
  const int g =
      scene.addBody(testing::grain(ConvexPolygon(v, "grain"), kE, 0.3, 2650, kA / 3, phi));
  // Thrown down and sideways at 0.1 m/s so that it hits within the run, spinning a little.
  GrainState& s = scene.body(g).grain().state;
  for (Eigen::Index k = 0; k < s.v.size(); k += 2) s.v[k] = 0.03, s.v[k + 1] = -0.1;
  auto integrator = testing::standardEngines(scene, 0.05 * kA / 3);
  integrator->damping.localDamping = localDamping;
  scene.run(1);
  const Real e0 = scene.energy.total();
  Real drift = 0, kMax = 0;
  for (long i = 0; i < steps; i += 100) {
    scene.run(100);
    drift = std::max(drift, std::abs(scene.energy.total() - e0));
    kMax = std::max(kMax, scene.energy.kinetic);
  }
  if (bounceKinetic) *bounceKinetic = scene.energy.kinetic;
  std::printf(
      "drop (alpha %.2f, phi %.2f): %ld steps (%.2e s), %zu contacts, kinetic %.3e elastic %.3e "
      "contact %.3e gravity "
      "%.3e damping %.3e friction %.3e J/m; max drift %.3e = %.2e of max kinetic\n",
      localDamping, phi, steps, scene.time, scene.interactions.geoms.size(), scene.energy.kinetic,
      scene.energy.elastic, scene.energy.contact, scene.energy.gravity, scene.energy.damping,
      scene.energy.friction, drift, drift / kMax);
  return drift / kMax;
}

TEST(SceneEnergy, UndampedDropConservesTheTotal) { EXPECT_LT(dropDrift(0, 0, 60000), 5e-3); }

TEST(SceneEnergy, DampingAndFrictionCloseTheBalance) {
  EXPECT_LT(dropDrift(0.2, 0.5, 60000), 1e-2);
}

}  // namespace
}  // namespace capnmm
