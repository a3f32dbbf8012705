// SPDX-License-Identifier: MIT
// AabbCollider with a Verlet distance: the pair list it keeps between searches covers every
// pair whose grown boxes overlap, so a run with it is bit for bit the run that searches every
// step (contacts, shear histories, every DOF), with far fewer searches.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/errors.hpp"
#include "scene/AabbCollider.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3, kE = 1e8;

// Five grains thrown down (0.1 m/s, some sideways) onto a floor between side walls, friction
// on: they hit, slide, bounce and stack, so pairs come and go.
std::shared_ptr<AabbCollider> build(Scene& scene, Real verletDistance) {
  scene.gravity = Vec2(0, -9.81);
  const Real h = kA / 3, phi = 0.5, gap = 2e-3 * kA;
  scene.addBody(testing::wall(box({-kA, -kA}, {4.2 * kA, 0}), kE, phi));
  scene.addBody(testing::wall(box({-kA, 0}, {0, 5 * kA}), kE, phi));
  scene.addBody(testing::wall(box({3.2 * kA, 0}, {4.2 * kA, 5 * kA}), kE, phi));
  for (int i = 0; i < 3; ++i) {
    const Real x0 = 0.05 * kA + i * 1.05 * kA, y0 = gap * (i + 1);
    scene.addBody(testing::grain(box({x0, y0}, {x0 + kA, y0 + kA}), kE, 0.25, 2650, h, phi));
  }
  const Real top = kA + 4 * gap;
  scene.addBody(testing::grain(
      ConvexPolygon({{0.6 * kA, top}, {1.5 * kA, top + 0.05 * kA}, {1.05 * kA, top + 0.8 * kA}},
                    "top"),
      kE, 0.25, 2650, h, phi));
  scene.addBody(
      testing::grain(box({1.8 * kA, top}, {2.7 * kA, top + 0.8 * kA}), kE, 0.25, 2650, h, phi));
  for (std::size_t b = 3; b < scene.bodies().size(); ++b) {
    Eigen::VectorXd& v = scene.body(static_cast<int>(b)).grain().state.v;
    for (Eigen::Index k = 0; k < v.size(); k += 2) v[k] = 0.03 * (b % 2 ? 1 : -1), v[k + 1] = -0.1;
  }
  testing::standardEngines(scene, 0.05 * h);
  auto collider = std::dynamic_pointer_cast<AabbCollider>(scene.engines[1]);
  collider->verletDistance = verletDistance;
  return collider;
}

TEST(VerletCollider, SameRunBitForBitWithFewerSearches) {
  Scene every, verlet;
  build(every, 0);
  const auto kept = build(verlet, 2e-3 * kA);
  std::size_t mostContacts = 0, mostPairsEvery = 0, mostPairsKept = 0;
  for (int chunk = 0; chunk < 40; ++chunk) {
    every.run(100);
    verlet.run(100);
    mostContacts = std::max(mostContacts, every.interactions.geoms.size());
    mostPairsEvery = std::max(mostPairsEvery, every.interactions.potentialPairs.size());
    mostPairsKept = std::max(mostPairsKept, verlet.interactions.potentialPairs.size());
    ASSERT_EQ(every.interactions.geoms.size(), verlet.interactions.geoms.size()) << chunk;
    for (std::size_t k = 0; k < every.interactions.forces.size(); ++k)
      ASSERT_EQ(every.interactions.forces[k].forceOnVertexBody,
                verlet.interactions.forces[k].forceOnVertexBody);
  }
  for (std::size_t b = 3; b < every.bodies().size(); ++b) {
    const GrainState &s = every.body(static_cast<int>(b)).grain().state,
                     &t = verlet.body(static_cast<int>(b)).grain().state;
    EXPECT_EQ((s.u - t.u).cwiseAbs().maxCoeff(), 0.0) << "body " << b;
    EXPECT_EQ((s.v - t.v).cwiseAbs().maxCoeff(), 0.0) << "body " << b;
  }
  std::printf(
      "verlet collider (dt %.2e s): %ld searches in %ld steps; at most %zu contacts, %zu pairs "
      "(every step) / %zu (kept)\n",
      verlet.timeStep(), kept->searches(), verlet.iter, mostContacts, mostPairsEvery,
      mostPairsKept);
  EXPECT_GT(mostContacts, 10u);  // the grains did collide
  EXPECT_GT(kept->searches(), 1);  // grains left their searched boxes: the list was renewed
  EXPECT_LT(kept->searches(), verlet.iter / 10);
}

TEST(VerletCollider, BadDistanceIsRefusedByName) {
  Scene scene;
  const auto collider = build(scene, -1);
  try {
    scene.run(1);
    ADD_FAILURE() << "negative verletDistance accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("verletDistance:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace capnmm
