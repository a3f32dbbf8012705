// SPDX-License-Identifier: MIT
// A run saved to a checkpoint and resumed in a freshly built scene continues bit for bit as the
// uninterrupted run (determinism of the step and completeness of the saved state), with a
// capillary engine too between two of its water updates; a checkpoint of a different scene, or
// a damaged capillary entry, is rejected without touching it.
#include <gtest/gtest.h>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "scene/CallbackEngine.hpp"
#include "scene/CapillaryEngine.hpp"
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

constexpr Real kR = 1e-5;      // capillary grains' radius [m]
constexpr Real kTs = 0.07275;  // surface tension [N/m]

// Two soft free 36-gon grains 0.2 R apart that a water bridge draws together; the water is
// re-solved every 7 steps (engine 3, before the integrator).
std::shared_ptr<CapillaryEngine> bridge(Scene& scene) {
  for (Real x : {-1.1 * kR, 1.1 * kR}) {
    std::vector<Vec2> v;
    for (int i = 0; i < 36; ++i) v.push_back(Vec2(x, 0) + kR * unitAt(2 * kPi * i / 36));
    scene.addBody(testing::grain(ConvexPolygon(v, "36-gon"), 1e9, 0.3, 3000, 0.5 * kR, 0.4));
  }
  testing::standardEngines(scene, 0.01 * kR);
  auto cap = std::make_shared<CapillaryEngine>();
  cap->updatePeriod = 7;
  scene.engines.insert(scene.engines.end() - 1, cap);
  return cap;
}

// Runs 100 steps, saves, runs 60 more; a second scene loads the file and runs the same 60:
// the same DOFs, solves and last result.
void expectCapillaryResume(const std::function<void(CapillaryEngine&)>& control) {
  // One file per test: ctest may run the tests that share this function at the same time.
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string("capnmm_capillary_checkpoint_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json");
  Scene a;
  auto capA = bridge(a);
  control(*capA);
  a.run(100);  // 100 = 14 * 7 + 2: between two solves
  saveCheckpoint(a, path.string());
  a.run(60);

  Scene b;
  auto capB = bridge(b);
  control(*capB);
  loadCheckpoint(b, path.string());
  ASSERT_TRUE(capB->result());
  EXPECT_EQ(capB->updates(), 15);
  b.run(60);
  std::filesystem::remove(path);
  EXPECT_EQ(snapshot(a), snapshot(b));
  EXPECT_EQ(capA->updates(), capB->updates());
  EXPECT_EQ(capA->waterArea, capB->waterArea);
  EXPECT_EQ(capA->result()->radius, capB->result()->radius);
  EXPECT_EQ(capA->result()->iterations, capB->result()->iterations);
  EXPECT_EQ(capB->result()->nMenisci, 2);  // one bridge, on target
  EXPECT_TRUE(capB->result()->areaMatched);
  // The bridge did move the grains within the resumed part.
  EXPECT_GT(testing::centroidDisplacement(b.body(0)).x(), 0);
}

TEST(Checkpoint, CapillaryRunWithHeldWaterResumesBitForBitBetweenUpdates) {
  expectCapillaryResume([](CapillaryEngine& c) {
    c.suction = kTs / (0.4 * kR);
    c.conserveWater = true;  // from the first solve on: its water area, warm-started
  });
}

TEST(Checkpoint, CapillaryRunWithVolumeControlResumesBitForBitBetweenUpdates) {
  expectCapillaryResume([](CapillaryEngine& c) { c.waterArea = 0.05 * kR * kR; });
}

TEST(Checkpoint, EveryDamagedFieldIsRejectedByNameAndLeavesTheSceneUntouched) {
  // iter -5 or 1e30 (a float cast to an integer: undefined), time -1 or 1e308, displacements of
  // 1e300, masses of 1e308 and body ids of 99 or -7 used to be accepted; damaged capillary loads
  // were already refused.
  const auto path = std::filesystem::temp_directory_path() / "capnmm_checkpoint_fields.json";
  Scene a;
  bridge(a)->suction = kTs / (0.4 * kR);
  a.run(10);
  saveCheckpoint(a, path.string());
  std::ifstream in(path);
  const nlohmann::json good = nlohmann::json::parse(in);
  ASSERT_GT(good.at("engines").at(3).at("capillary").at("loads").size(), 0u);

  Scene b;
  auto cap = bridge(b);
  cap->suction = kTs / (0.4 * kR);
  b.run(3);
  const std::vector<Real> before = snapshot(b);
  const Real timeBefore = b.time;
  int rejected = 0;
  auto expectRejected = [&](const std::string& pointer, const nlohmann::json& value,
                            const std::string& field) {
    nlohmann::json bad = good;
    bad[nlohmann::json::json_pointer(pointer)] = value;
    std::ofstream(path) << bad.dump();
    try {
      loadCheckpoint(b, path.string());
      ADD_FAILURE() << pointer << " = " << value.dump() << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field + ": "), std::string::npos)
          << pointer << " = " << value.dump() << ": " << e.what();
      ++rejected;
    }
    EXPECT_EQ(snapshot(b), before) << pointer;
    EXPECT_EQ(b.iter, 3) << pointer;
    EXPECT_EQ(b.time, timeBefore) << pointer;
    EXPECT_EQ(cap->updates(), 1) << pointer;
  };
  expectRejected("/iter", -5, "iter");
  expectRejected("/iter", 1e30, "iter");
  expectRejected("/iter", 2.5, "iter");
  expectRejected("/time", -1.0, "time");
  expectRejected("/time", 1e308, "time");
  expectRejected("/dt", -1.0, "dt");
  expectRejected("/dt", 1.0, "dt");  // above the critical step: found while applying, undone
  expectRejected("/energy/kinetic", nullptr, "energy.kinetic");
  expectRejected("/unbalancedForce", 1e300, "unbalancedForce");
  expectRejected("/bodies/0/u/0", 1e300, "bodies[0].u[0]");
  expectRejected("/bodies/0/mass/0", 1e308, "bodies[0].mass[0]");
  expectRejected("/bodies/0/steps", -3, "bodies[0].steps");
  expectRejected("/bodies/0/time", -1.0, "bodies[0].time");
  expectRejected("/bodies/0/patches", 1e30, "bodies[0].patches");
  // A NaN is written as null.
  expectRejected("/engines/3/capillary/loads/0/force",
                 nlohmann::json::array({nullptr, 0.0}), "engines[3].capillary.loads[0].force.x");
  expectRejected("/engines/3/capillary/loads/0/body", 2, "engines[3].capillary.loads[0].body");
  expectRejected("/engines/3/capillary/loads/0/body", 99, "engines[3].capillary.loads[0].body");
  expectRejected("/engines/3/capillary/loads/0/body", -7, "engines[3].capillary.loads[0].body");
  expectRejected("/engines/3/capillary/updates", -1, "engines[3].capillary.updates");
  std::printf("%d damaged checkpoints rejected by name, the scene untouched\n", rejected);
  std::filesystem::remove(path);
}

TEST(Checkpoint, DamagedContactHistoryIsRejectedByNameAndLeavesTheSceneUntouched) {
  // Contact keys are ids of the scene's bodies and indices of their boundaries; states are 1
  // (locked) or 2 (sliding).
  const auto path = std::filesystem::temp_directory_path() / "capnmm_checkpoint_contacts.json";
  Scene a;
  build(a);
  a.run(3000);
  saveCheckpoint(a, path.string());
  std::ifstream in(path);
  const nlohmann::json good = nlohmann::json::parse(in);
  std::size_t loop = 0;
  while (!good.at("engines").at(loop).contains("contacts")) ++loop;
  ASSERT_GT(good["engines"][loop]["contacts"].size(), 0u);

  Scene b;
  build(b);
  b.run(100);
  const std::vector<Real> before = snapshot(b);
  const std::string f = "engines[" + std::to_string(loop) + "].contacts[0]";
  for (const auto& [at, value] : std::vector<std::pair<int, nlohmann::json>>{
           {0, 99}, {2, -7}, {1, 1e6}, {3, 1000000}, {4, nullptr}, {8, 5}, {8, 1.5}}) {
    nlohmann::json bad = good;
    bad["engines"][loop]["contacts"][0][static_cast<std::size_t>(at)] = value;
    std::ofstream(path) << bad.dump();
    const std::string field = f + "[" + std::to_string(at) + "]";
    try {
      loadCheckpoint(b, path.string());
      ADD_FAILURE() << field << " = " << value.dump() << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field + ": "), std::string::npos) << e.what();
    }
    EXPECT_EQ(snapshot(b), before) << field;
    EXPECT_EQ(b.iter, 100) << field;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace capnmm
