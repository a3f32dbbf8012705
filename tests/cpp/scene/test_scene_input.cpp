// SPDX-License-Identifier: MIT
// Bad scene input is rejected with an InputError naming the field: a time step above the
// critical bound, unknown blocked-DOF letters, non-positive density, spacing or mass scale.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

// Runs f and returns the InputError message ("" if none was thrown).
template <class F>
std::string inputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneInput, TimeStepAboveTheCriticalBoundIsRejected) {
  Scene scene;
  scene.addBody(testing::grain(box({0, 0}, {1e-3, 1e-3}), 1e8, 0.3, 2650, 3e-4, 0));
  testing::standardEngines(scene, 1e-5);
  const Real critical = scene.criticalTimeStep();
  ASSERT_GT(critical, 0);
  EXPECT_EQ(inputErrorOf([&] { scene.setTimeStep(0.9 * critical); }), "");
  EXPECT_NE(inputErrorOf([&] { scene.setTimeStep(1.1 * critical); }).find("dt: "),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { scene.setTimeStep(-1); }).find("dt: "), std::string::npos);
  // A stiffer contact law added after dt was fixed: run() checks again.
  scene.setTimeStep(0.9 * critical);
  auto loop = std::static_pointer_cast<InteractionLoop>(scene.engines[2]);
  loop->phys.beta = 1000;
  EXPECT_NE(inputErrorOf([&] { scene.run(1); }).find("dt: "), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { scene.run(-1); }).find("count: "), std::string::npos);
}

TEST(SceneInput, BadBodyFieldsAreRejected) {
  EXPECT_EQ(parseBlockedDofs("xyZ", "blockedDOFs"), kBlockAll);
  EXPECT_EQ(parseBlockedDofs("", "blockedDOFs"), 0u);
  EXPECT_NE(inputErrorOf([] { parseBlockedDofs("xz", "blockedDOFs"); }).find("blockedDOFs: "),
            std::string::npos);
  const ConvexPolygon sq = box({0, 0}, {1, 1});
  EXPECT_NE(inputErrorOf([&] { Body::rigid(sq, 0, GrainMat{}, 0); }).find("density: "),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              Body::deformable(sq, ElasticMaterial(1e8, 0.3, 2650), GrainMat{}, 0);
            }).find("spacing"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { ElasticMaterial(1e8, 0.5, 2650); }).find("poisson"),
            std::string::npos);
  auto b = Body::rigid(sq, 2650, GrainMat{}, 0);
  EXPECT_NE(inputErrorOf([&] { b->setMassScale(0.5); }).find("mass_scale: "), std::string::npos);
  Scene scene;
  scene.addBody(b);
  EXPECT_NE(inputErrorOf([&] { scene.addBody(b); }).find("body: "), std::string::npos);
}

TEST(SceneInput, DensityScalingReachesTheRequestedStepWithoutChangingTheWeight) {
  Scene scene;
  auto g = testing::grain(box({0, 0}, {1e-3, 1e-3}), 1e8, 0.3, 2650, 3e-4, 0);
  const Real weight = g->mass();
  scene.addBody(g);
  testing::standardEngines(scene, 1e-5);
  const Real dt = 20 * scene.timeStep();
  scene.scaleDensityForTimeStep(dt);
  EXPECT_EQ(scene.timeStep(), dt);
  EXPECT_GE(scene.timeStepSafety * scene.criticalTimeStep(), dt * (1 - 1e-12));
  // dt0 = safety 2 / sqrt(el + ct); the scaling gives max(el, ct) / f half of (2 safety / dt)^2
  // = (el + ct) / 400, so f = 800 max(el, ct) / (el + ct), between 400 and 800.
  EXPECT_GE(g->massScale(), 400 * (1 - 1e-9));
  EXPECT_LE(g->massScale(), 800 * (1 + 1e-9));
  EXPECT_DOUBLE_EQ(g->mass(), weight);
}

}  // namespace
}  // namespace capnmm
