// SPDX-License-Identifier: MIT
// Per-engine timing (YADE's O.timingEnabled, execTime, execCount): nothing is counted while it is
// off; while it is on, every engine that runs adds its calls and at least its action's duration,
// and engines that do not run (dead, periodic between periods) add nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "scene/scene.hpp"

namespace capnmm {
namespace {

constexpr auto kNap = std::chrono::microseconds(200);

// An engine whose action takes at least kNap.
class Napper : public PeriodicEngine {
 public:
  void action(Scene&) override { std::this_thread::sleep_for(kNap); }
  std::string className() const override { return "Napper"; }
};

TEST(SceneTiming, CountsOnlyWhileEnabledAndOnlyEnginesThatRun) {
  Scene scene;
  auto always = std::make_shared<Napper>(), every3 = std::make_shared<Napper>(),
       dead = std::make_shared<Napper>();
  every3->iterPeriod = 3;
  dead->dead = true;
  scene.engines = {always, every3, dead};
  scene.run(4);  // off: every3 runs at iter 0 and 3
  for (const auto& e : scene.engines) {
    EXPECT_EQ(e->execCount, 0);
    EXPECT_EQ(e->execTime, 0);
  }
  scene.timingEnabled = true;
  scene.run(6);  // iter 4 to 9: every3 runs at 6 and 9
  EXPECT_EQ(always->execCount, 6);
  EXPECT_EQ(every3->execCount, 2);
  EXPECT_EQ(every3->nDone, 4);
  EXPECT_EQ(dead->execCount, 0);
  EXPECT_EQ(dead->execTime, 0);
  const long long nap = std::chrono::nanoseconds(kNap).count();
  EXPECT_GE(always->execTime, 6 * nap);
  EXPECT_GE(every3->execTime, 2 * nap);
  scene.timingEnabled = false;
  scene.run(3);
  EXPECT_EQ(always->execCount, 6);
}

}  // namespace
}  // namespace capnmm
