// SPDX-License-Identifier: MIT
// The capillary engine in the engine list: the nodal loads it puts on a grain's patches add up
// to the solver's force and moment on that grain, an isolated bridge pulls the two grains with
// equal and opposite forces, and with the water held the area stays at its target while the
// bridge draws the grains together.
#include <gtest/gtest.h>

#include "scene/CapillaryEngine.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

constexpr Real kR = 1e-5;  // grain radius [m]

// A regular 36-gon of radius R with a vertex pointing along +x (towards its neighbour).
ConvexPolygon gon36(Vec2 centre) {
  std::vector<Vec2> v;
  for (int i = 0; i < 36; ++i) v.push_back(centre + kR * unitAt(2 * kPi * i / 36));
  return ConvexPolygon(v, "36-gon");
}

// Two 36-gon grains a gap apart along x, NMM-meshed, and the engine list with a capillary
// engine after the interaction loop.
std::shared_ptr<CapillaryEngine> twoGrains(Scene& scene, Real gap, bool fixed, Real E) {
  for (Real x : {-kR - 0.5 * gap, kR + 0.5 * gap}) {
    auto g = testing::grain(gon36({x, 0}), E, 0.3, 3000, 0.5 * kR, 25 * kPi / 180);
    g->setFixed(fixed);
    scene.addBody(g);
  }
  auto integrator = testing::standardEngines(scene, 0.01 * kR);
  integrator->damping.localDamping = 0.5;
  auto cap = std::make_shared<CapillaryEngine>();
  scene.engines.insert(scene.engines.end() - 1, cap);
  return cap;
}

// Resultant and moment about `about` of a grain's external patch forces.
std::pair<Vec2, Real> resultant(const Body& b, const Vec2& about) {
  const GrainState& s = b.grain().state;
  Vec2 f(0, 0);
  Real m = 0;
  for (std::size_t p = 0; p < b.grain().cover.patches().size(); ++p) {
    const Vec2 fp = s.externalForce.segment<2>(static_cast<Eigen::Index>(2 * p));
    f += fp;
    m += cross(b.grain().cover.patches()[p].position - about, fp);
  }
  return {f, m};
}

TEST(CapillaryEngine, NodalLoadsAddUpToTheSolversForceAndMoment) {
  Scene scene;
  auto cap =
      twoGrains(scene, 0.1 * kR, true, 2e11);  // fixed-grain mode: the loads do not move them
  cap->suction = 0.07275 / (0.3 * kR);
  scene.engines.erase(scene.engines.end() - 1);  // no integrator: keep the forces of this step
  scene.run(1);
  ASSERT_TRUE(cap->result());
  const CapillaryResult& r = *cap->result();
  ASSERT_EQ(r.nMenisci, 2);
  for (int b = 0; b < 2; ++b) {
    const Body& body = scene.body(b);
    const auto [f, m] = resultant(body, body.reference().centroid());
    const Vec2 expected = r.bodies[static_cast<std::size_t>(b)].force;
    EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm()) << b;
    // sum_k X_k x f_k = X x F for each point load (weights reproduce X), so the moments match.
    EXPECT_NEAR(m, r.bodies[static_cast<std::size_t>(b)].torque, 1e-12 * expected.norm() * kR);
  }
  EXPECT_LT((r.bodies[0].force + r.bodies[1].force).norm(), 1e-12 * r.bodies[0].force.norm());
  EXPECT_GT(r.bodies[0].force.x(), 0);  // the bridge pulls the left grain to the right
}

TEST(CapillaryEngine, HeldWaterAreaStaysOnTargetWhileTheGrainsMove) {
  Scene scene;
  auto cap = twoGrains(scene, 0.2 * kR, false, 1e9);  // soft: they move within the run
  cap->suction = 0.07275 / (0.4 * kR);
  cap->conserveWater = true;
  scene.run(1);
  const Real target = cap->waterArea;
  ASSERT_GT(target, 0);
  const Real x0 = scene.body(1).current()[18].x();  // the right grain's leftmost vertex
  Real worst = 0;
  for (int i = 0; i < 20; ++i) {
    scene.run(250);
    worst = std::max(worst, std::abs(cap->result()->waterArea / target - 1));
  }
  const Real drawn = x0 - scene.body(1).current()[18].x();
  std::printf(
      "held water: %ld updates, the grains came %.3e m closer (gap %.3e m), max |A/A0 - "
      "1| = %.2e, r %.4e -> %.4e m\n",
      cap->updates(), 2 * drawn, 0.2 * kR, worst, 0.07275 / (0.07275 / (0.4 * kR)),
      cap->result()->radius);
  EXPECT_GT(drawn, 0.01 * kR);  // the bridge really moved them
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace capnmm
