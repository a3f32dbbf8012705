// SPDX-License-Identifier: MIT
// test_parallel_step.cpp: the engines' parallel loops (core/parallel.hpp) give the same scene,
// bit for bit, on 1, 2 or 3 threads (each grain and each pair writes only its own outputs, sums
// run in body order); parallelFor rethrows the lowest failing index's exception; setThreads
// refuses n < 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parallel.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

constexpr Real kA = 1e-3;  // grain size [m]

/// Everything a step changes: time, energies, unbalanced force, every grain's u and v.
std::vector<Real> snapshot(const Scene& scene) {
  std::vector<Real> out{scene.time,           scene.unbalancedForce, scene.energy.kinetic,
                        scene.energy.elastic, scene.energy.contact,  scene.energy.damping};
  for (const auto& b : scene.bodies()) {
    if (!b->isDeformable()) continue;
    const GrainState& s = b->grain().state;
    out.insert(out.end(), s.u.data(), s.u.data() + s.u.size());
    out.insert(out.end(), s.v.data(), s.v.data() + s.v.size());
  }
  return out;
}

/// 20 grains (squares and tilted pentagons, rows alternating) pressed into a box, overlapping, run
/// 400 damped steps under gravity on `n` threads.
std::vector<Real> pressedGrains(int n) {
  const int before = threads();
  setThreads(n);
  Scene scene;
  scene.gravity = Vec2(0, -9.81);
  scene.trackEnergy = true;
  scene.addBody(testing::wall(box({-kA, -kA}, {6 * kA, 0}), 1e8, 0.5));
  scene.addBody(testing::wall(box({-kA, 0}, {0, 6 * kA}), 1e8, 0.5));
  scene.addBody(testing::wall(box({5.1 * kA, 0}, {6 * kA, 6 * kA}), 1e8, 0.5));
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 5; ++col) {
      const Vec2 c(0.5 * kA + col * kA, 0.47 * kA + row * kA);  // neighbours overlap
      const Real r = 0.52 * kA;
      std::vector<Vec2> v;
      const int corners = row % 2 == 0 ? 4 : 5;
      for (int k = 0; k < corners; ++k) {
        const Real a = 0.3 * row + 2 * kPi * k / corners;
        v.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
      }
      scene.addBody(testing::grain(ConvexPolygon(v, "grain"), 1e8, 0.25, 2650, kA / 3, 0.5));
    }
  testing::standardEngines(scene, 0.02 * kA)->damping.localDamping = 0.3;
  scene.run(400);
  setThreads(before);
  return snapshot(scene);
}

TEST(ParallelStep, SameSceneBitForBitOnOneTwoAndThreeThreads) {
  const std::vector<Real> one = pressedGrains(1);
  const std::vector<Real> two = pressedGrains(2), three = pressedGrains(3);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), three.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < one.size(); ++k) differ += one[k] != two[k] || one[k] != three[k];
  std::printf(
      "parallel step: %zu values, %zu differ between 1, 2 and 3 threads; contact "
      "energy %.3e J/m\n",
      one.size(), differ, one[4]);
  EXPECT_GT(one[4], 0);  // the grains touch: contacts were found on several threads
  EXPECT_EQ(differ, 0u);
}

TEST(ParallelStep, ParallelForRethrowsTheLowestFailingIndex) {
  std::vector<int> done(100, 0);
  try {
    parallelFor(done.size(), [&](std::size_t i) {
      done[i] = 1;
      if (i == 70 || i == 30) throw std::runtime_error("item " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 30");
  }
  EXPECT_EQ(std::count(done.begin(), done.end(), 1), 100);  // the other items still ran
}

TEST(ParallelStep, SetThreadsRefusesLessThanOne) {
  try {
    setThreads(0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace capnmm
