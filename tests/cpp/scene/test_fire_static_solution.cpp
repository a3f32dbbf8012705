// SPDX-License-Identifier: MIT
// FIRE relaxation (NmmIntegrator::fire) against Cundall damping on an elastic problem with one
// static solution: a square NMM grain squeezed between two rigid frictionless plates (the top
// one driven down, then held; as in test_grain_between_plates.cpp). With no friction and no
// rearrangement the rest state does not depend on the path to it, so the two relaxations,
// started from the same loaded state, must end in the same displacement field and plate force.
// Also: a FIRE run checkpointed and resumed ends bit for bit where the unbroken run does.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "scene/checkpoint.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3, kE = 1e8, kNu = 0.3, kRho = 2650, kH = kA / 4;
constexpr int kTop = 1, kGrain = 2;

// The loaded grain: the top plate driven down by 1.1e-3 a at 0.01 m/s with damping 0.3.
struct Plates {
  Scene scene;
  std::shared_ptr<NmmIntegrator> integrator;
  Plates() {
    scene.addBody(testing::wall(box({-0.5 * kA, -kA}, {1.5 * kA, 0}), kE, 0));
    scene.addBody(testing::wall(box({-0.5 * kA, kA}, {1.5 * kA, 2 * kA}), kE, 0));
    scene.addBody(testing::grain(box({0, 0}, {kA, kA}), kE, kNu, kRho, kH, 0));
    integrator = testing::standardEngines(scene, 0.05 * kH);
    integrator->damping.localDamping = 0.3;
    const Real travel = 1.1e-3 * kA, v = 0.01;
    scene.body(kTop).rigid().velocity = Vec2(0, -v);
    scene.run(std::lround(travel / v / scene.timeStep()));
    scene.body(kTop).rigid().velocity = Vec2(0, 0);
  }
  // Runs chunks of 500 steps until the unbalanced force is below `tolerance`; returns the steps.
  long relax(Real tolerance) {
    long steps = 0;
    while (steps < 2000000 && !(steps >= 2000 && scene.unbalancedForce < tolerance)) {
      scene.run(500);
      steps += 500;
    }
    return steps;
  }
  const Eigen::VectorXd& u() { return scene.body(kGrain).grain().state.u; }
  Real plateForce() { return scene.body(kTop).rigid().force.y(); }
};

// u without its mean x translation (a rigid mode the frictionless plates leave free) [m].
Eigen::VectorXd withoutSlide(Eigen::VectorXd u) {
  Real mean = 0;
  for (Eigen::Index k = 0; k < u.size(); k += 2) mean += u[k];
  mean /= static_cast<Real>(u.size() / 2);
  for (Eigen::Index k = 0; k < u.size(); k += 2) u[k] -= mean;
  return u;
}

TEST(FireStaticSolution, ElasticGrainBetweenPlatesRestsWhereTheDampedRunRests) {
  constexpr Real kRest = 1e-10;  // unbalanced force of both rests
  Plates damped, fire;
  const long dampedSteps = damped.relax(kRest);
  fire.integrator->damping.localDamping = 0;
  fire.integrator->fire.enabled = true;
  const long fireSteps = fire.relax(kRest);
  const Eigen::VectorXd a = withoutSlide(damped.u()), b = withoutSlide(fire.u());
  const Real du = (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
  const Real dF = std::abs(damped.plateForce() / fire.plateForce() - 1);
  std::printf(
      "plates to rest (unbalanced < %.0e): damped 0.3 %ld steps, FIRE %ld steps (%ld stops); "
      "max |u difference| / max |u| = %.2e, plate force ratio - 1 = %.2e\n",
      kRest, dampedSteps, fireSteps, fire.integrator->fireState.stops, du, dF);
  EXPECT_LT(damped.scene.unbalancedForce, kRest);
  EXPECT_LT(fire.scene.unbalancedForce, kRest);
  EXPECT_LT(du, 1e-6);
  EXPECT_LT(dF, 1e-6);
  EXPECT_GT(fire.integrator->fireState.stops, 0);  // FIRE did act
}

TEST(FireStaticSolution, CheckpointedFireRunResumesBitForBit) {
  Plates whole, broken;
  for (Plates* p : {&whole, &broken}) {
    p->integrator->damping.localDamping = 0;
    p->integrator->fire.enabled = true;
    p->scene.run(3000);
  }
  const auto path = std::filesystem::temp_directory_path() / "capnmm_fire_checkpoint_test.json";
  saveCheckpoint(broken.scene, path.string());
  Plates resumed;
  resumed.integrator->damping.localDamping = 0;
  resumed.integrator->fire.enabled = true;
  loadCheckpoint(resumed.scene, path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.integrator->fireState.alpha, broken.integrator->fireState.alpha);
  EXPECT_EQ(resumed.integrator->fireState.stops, broken.integrator->fireState.stops);
  whole.scene.run(3000);
  resumed.scene.run(3000);
  EXPECT_GT(whole.integrator->fireState.stops, 0);
  EXPECT_EQ(resumed.integrator->fireState.stops, whole.integrator->fireState.stops);
  EXPECT_EQ((resumed.u() - whole.u()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(resumed.plateForce(), whole.plateForce());
}

}  // namespace
}  // namespace capnmm
