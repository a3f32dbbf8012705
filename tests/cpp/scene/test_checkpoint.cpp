// SPDX-License-Identifier: MIT
// A run saved to a checkpoint and resumed in a freshly built scene continues bit for bit as the
// uninterrupted run (determinism of the step and completeness of the saved state); a checkpoint
// of a different scene is rejected without touching it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "scene/CallbackEngine.hpp"
#include "scene/checkpoint.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3;

// Floor, two frictional grains falling on it, a free rigid block and a periodic engine.
void build(Scene& scene) {
  scene.gravity = Vec2(0, -9.81);
  scene.trackEnergy = true;
  scene.addBody(testing::wall(box({-kA, -kA}, {4 * kA, 0}), 1e8, 0.5));
  scene.addBody(testing::grain(box({0, 0}, {kA, kA}), 1e8, 0.25, 2650, kA / 3, 0.5));
  std::vector<Vec2> tilted;
  for (int i = 0; i < 5; ++i)
    tilted.push_back(Vec2(0.6 * kA, 1.6 * kA) + 0.5 * kA * unitAt(0.2 + 2 * kPi * i / 5));
  scene.addBody(testing::grain(ConvexPolygon(tilted, "pentagon"), 1e8, 0.25, 2650, kA / 3, 0.5));
  scene.addBody(
      Body::rigid(box({2 * kA, 1e-6}, {3 * kA, 0.5 * kA}), 2650, testing::contactMat(1e8, 0.5), 0));
  auto integrator = testing::standardEngines(scene, 0.02 * kA);
  integrator->damping.localDamping = 0.1;
  auto counter = std::make_shared<CallbackEngine>();
  counter->iterPeriod = 7;
  counter->command = [](Scene&) {};
  scene.engines.push_back(counter);
}

// Every DOF of the scene, in order.
std::vector<Real> snapshot(const Scene& scene) {
  std::vector<Real> out{scene.time, scene.energy.total()};
  for (const auto& b : scene.bodies()) {
    if (b->isDeformable()) {
      const GrainState& s = b->grain().state;
      out.insert(out.end(), s.u.data(), s.u.data() + s.u.size());
      out.insert(out.end(), s.v.data(), s.v.data() + s.v.size());
    } else {
      const RigidState& r = b->rigid();
      out.insert(out.end(), {r.position.x(), r.position.y(), r.angle, r.velocity.x(),
                             r.velocity.y(), r.angularVelocity});
    }
  }
  return out;
}

TEST(Checkpoint, ResumedRunIsBitForBitTheUninterruptedOne) {
  const auto path = std::filesystem::temp_directory_path() / "capnmm_checkpoint_test.json";
  Scene a;
  build(a);
  a.run(3000);  // the pentagon has hit the square, the block slides
  std::size_t sheared = 0;
  for (const ContactForce& f : a.interactions.forces)
    sheared += f.state != ContactState::Open && f.shearForce != 0;
  ASSERT_GE(sheared, 2u);
  saveCheckpoint(a, path.string());
  a.run(2000);

  Scene b;
  build(b);
  loadCheckpoint(b, path.string());
  EXPECT_EQ(b.iter, 3000);
  b.run(2000);
  EXPECT_EQ(snapshot(a), snapshot(b));
  EXPECT_EQ(a.interactions.geoms.size(), b.interactions.geoms.size());
  const auto* pa = dynamic_cast<const PeriodicEngine*>(a.engines.back().get());
  const auto* pb = dynamic_cast<const PeriodicEngine*>(b.engines.back().get());
  EXPECT_EQ(pa->nDone, pb->nDone);

  // A different scene (one body fewer) is rejected and left as it was.
  Scene c;
  build(c);
  Scene d;
  d.addBody(testing::wall(box({-kA, -kA}, {4 * kA, 0}), 1e8, 0.5));
  testing::standardEngines(d, 0.02 * kA);
  const std::vector<Real> before = snapshot(d);
  try {
    loadCheckpoint(d, path.string());
    ADD_FAILURE() << "mismatched checkpoint accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies: "), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(d), before);
  // A damaged file names the path.
  std::ofstream(path) << "{\"format\": \"capnmm-checkpoint\", \"version\": 1, \"bodies\": [";
  try {
    loadCheckpoint(c, path.string());
    ADD_FAILURE() << "damaged checkpoint accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("path: "), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace capnmm
