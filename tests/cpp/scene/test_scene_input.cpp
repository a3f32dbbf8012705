// SPDX-License-Identifier: MIT
// Bad scene input is rejected with an InputError naming the field: a time step above the
// critical bound, unknown blocked-DOF letters, non-positive density, spacing or mass scale.
#include <gtest/gtest.h>

#include <cstdio>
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
  const Eigen::VectorXd trueMass = g->grain().state.mass;
  scene.addBody(g);
  testing::standardEngines(scene, 1e-5);
  const Real dt = 4 * scene.timeStep();
  scene.scaleDensityForTimeStep(dt);
  EXPECT_EQ(scene.timeStep(), dt);
  EXPECT_GE(scene.timeStepSafety * scene.criticalTimeStep(), dt * (1 - 1e-12));
  EXPECT_DOUBLE_EQ(g->mass(), weight);
  EXPECT_EQ(g->trueMass(), trueMass);
  // Selective: no DOF loses inertia, the light rim patches gain, and some heavy interior patch
  // keeps its true mass; a uniform scaling would need (dt ratio)^2 = 16 or more.
  const Eigen::VectorXd& m = g->grain().state.mass;
  std::size_t untouched = 0;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    EXPECT_GE(m[i], trueMass[i]);
    untouched += m[i] == trueMass[i];
  }
  EXPECT_GT(untouched, 0u);
  EXPECT_GT(g->massScale(), 1);
  EXPECT_LT(g->massScale(), 16);
  std::printf(
      "selective mass scaling for 4x the step: inertia / mass = %.2f, %zu of %td DOFs "
      "unchanged\n",
      g->massScale(), untouched, m.size());
}

}  // namespace
}  // namespace capnmm
