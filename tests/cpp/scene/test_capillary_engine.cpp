// SPDX-License-Identifier: MIT
// The capillary engine in the engine list: the nodal loads it puts on a grain's patches add up
// to the solver's force and moment on that grain, an isolated bridge pulls the two grains with
// equal and opposite forces, and with the water held the area stays at its target while the
// bridge draws the grains together.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/errors.hpp"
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

// Two fixed 36-gon grains a gap apart, the left one meshed finely and deformed by a field that
// pushes its right end (x beyond 0.85 R of its centre) inward by `dent` R: the boundary kinks
// where the field steps, and is no longer convex.
void dentedPair(Scene& scene, Real dent) {
  const Real gap = 0.1 * kR;
  auto left = testing::grain(gon36({-kR - 0.5 * gap, 0}), 2e11, 0.3, 3000, 0.1 * kR, 0);
  auto right = testing::grain(gon36({kR + 0.5 * gap, 0}), 2e11, 0.3, 3000, 0.5 * kR, 0);
  for (auto& g : {left, right}) g->setFixed(true), scene.addBody(g);
  const Vec2 c = left->reference().centroid();
  left->grain().state.u = left->grain().cover.patchValuesOf([&](const Vec2& X) -> Vec2 {
    return X.x() - c.x() > 0.85 * kR ? Vec2(-dent * kR, 0) : Vec2(0, 0);
  });
  left->updateBoundary();
  testing::standardEngines(scene, 0.01 * kR);
  scene.engines.erase(scene.engines.end() - 1);  // no integrator: the grains keep their shapes
}

// Deepest vertex of a boundary inside its convex hull, per the hull's size.
Real dentDepth(const std::vector<Vec2>& boundary) {
  const ConvexPolygon hull(convexHull(boundary), "hull");
  Real deepest = 0;
  for (const Vec2& v : boundary) deepest = std::max(deepest, -hull.signedDistance(v));
  return deepest / (hull.aabb().hi - hull.aabb().lo).norm();
}

TEST(CapillaryEngine, SlightlyConcaveDeformedGrainIsSolvedOnItsConvexHull) {
  // A soft grain under load used to stop the coupled run: "polygon is not convex at vertex ..."
  Scene scene;
  dentedPair(scene, 0.05);
  const std::vector<Vec2>& boundary = scene.body(0).current();
  EXPECT_THROW(ConvexPolygon(boundary, "dented"), InputError);  // really concave
  const Real depth = dentDepth(boundary);
  EXPECT_GT(depth, 0);
  EXPECT_LT(depth, 1e-2);
  auto cap = std::make_shared<CapillaryEngine>();
  cap->suction = 0.07275 / (0.3 * kR);
  scene.engines.insert(scene.engines.end() - 1, cap);
  scene.run(1);
  ASSERT_TRUE(cap->result());
  const CapillaryResult& r = *cap->result();
  EXPECT_EQ(r.nMenisci, 2);
  EXPECT_LT(r.balance.relativeForce, 1e-10);
  // The loads reach the dented grain's patches whole.
  const auto [f, m] = resultant(scene.body(0), scene.body(0).reference().centroid());
  EXPECT_LT((f - r.bodies[0].force).norm(), 1e-12 * r.bodies[0].force.norm());
  std::printf("dent %.2e of the grain's size: forces %.6e, %.6e N/m, net %.1e of the largest\n",
              depth, r.bodies[0].force.x(), r.bodies[1].force.x(), r.balance.relativeForce);
}

TEST(CapillaryEngine, DeeplyConcaveGrainIsRefusedByName) {
  Scene scene;
  dentedPair(scene, 0.4);
  ASSERT_GT(dentDepth(scene.body(0).current()), 1e-2);
  auto cap = std::make_shared<CapillaryEngine>();
  cap->suction = 0.07275 / (0.3 * kR);
  scene.engines.insert(scene.engines.end() - 1, cap);
  try {
    scene.run(1);
    FAIL() << "a boundary dented deeply was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("O.bodies[0]"), std::string::npos) << what;
    EXPECT_NE(what.find("convex hull"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace capnmm
