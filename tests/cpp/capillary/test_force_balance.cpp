// SPDX-License-Identifier: MIT
// Newton's third law of the capillary forces (doc/theory.md §6): water at one pressure, bounded
// by solid and menisci of one radius, puts zero net force and torque on the bodies it wets.
// Property tests over random clusters and random walled packings, and one regression test for
// each configuration that used to leave the forces unbalanced.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include "capillary/capillary_solver.hpp"
#include "core/errors.hpp"
#include "scenes.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/skeleton_generator.hpp"

namespace capnmm {
namespace {

using scene::polygonBody;

// Round-off bound on the net force and torque, relative to the largest body force (and the
// median body size for the torque).
constexpr Real kBalance = 1e-10;

// A random convex polygon: 3 to 12 corners on an ellipse of mean radius `size`, turned.
std::vector<Vec2> randomPolygon(std::mt19937& rng, Real size) {
  std::uniform_int_distribution<int> corners(3, 12);
  std::uniform_real_distribution<Real> unit(0, 1);
  const int n = corners(rng);
  std::vector<Real> angles(static_cast<std::size_t>(n));
  for (Real& a : angles) a = 2 * kPi * unit(rng);
  std::sort(angles.begin(), angles.end());
  const Real stretch = 0.6 + 0.8 * unit(rng), turn = 2 * kPi * unit(rng);
  std::vector<Vec2> out;
  for (Real a : angles) {
    const Vec2 p(size * stretch * std::cos(a), size / stretch * std::sin(a));
    out.push_back(rotate(p, turn));
  }
  // Drop corners closer than 1e-3 size to their predecessor (a degenerate edge).
  std::vector<Vec2> kept;
  for (const Vec2& p : out)
    if (kept.empty() || (p - kept.back()).norm() > 1e-3 * size) kept.push_back(p);
  if (kept.size() > 3 && (kept.front() - kept.back()).norm() <= 1e-3 * size) kept.pop_back();
  return kept;
}

Real support(const std::vector<Vec2>& poly, const Vec2& u) {
  Real best = -std::numeric_limits<Real>::infinity();
  for (const Vec2& p : poly) best = std::max(best, p.dot(u));
  return best;
}

// True if an edge normal of either polygon separates them (they may touch).
bool separated(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (const auto* poly : {&a, &b})
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Vec2 edge = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Vec2 n = perpRight(edge).normalized();
      if (support(a, n) <= -support(b, -n) || support(b, n) <= -support(a, -n)) return true;
    }
  return false;
}

// A cluster of `count` grains, each placed against a random earlier one along a random
// direction with a gap drawn from {touching, overlapping slightly, apart by up to 0.4 size}.
std::vector<CapillaryBody> randomCluster(std::mt19937& rng, int count, Real size) {
  std::uniform_real_distribution<Real> unit(0, 1);
  const Real angles[] = {0, 10 * kPi / 180, 30 * kPi / 180, 60 * kPi / 180};
  std::vector<std::vector<Vec2>> polys;
  polys.push_back(randomPolygon(rng, size * (0.6 + 0.8 * unit(rng))));
  for (int attempt = 0; static_cast<int>(polys.size()) < count && attempt < 100 * count;
       ++attempt) {
    auto shape = randomPolygon(rng, size * (0.6 + 0.8 * unit(rng)));
    const std::size_t base = static_cast<std::size_t>(unit(rng) * polys.size()) % polys.size();
    const Vec2 u = unitAt(2 * kPi * unit(rng));
    const Real kind = unit(rng);
    const Real gap = kind < 0.4   ? 0
                     : kind < 0.6 ? -2e-3 * size * unit(rng)
                                  : 0.4 * size * unit(rng);
    const Real shift = support(polys[base], u) + support(shape, -u) + gap;
    for (Vec2& p : shape) p += shift * u;
    bool clear = true;
    for (std::size_t k = 0; k < polys.size() && clear; ++k)
      clear = k == base || separated(polys[k], shape);
    if (clear) polys.push_back(std::move(shape));
  }
  std::vector<CapillaryBody> out;
  for (std::size_t i = 0; i < polys.size(); ++i)
    out.push_back(polygonBody(polys[i], angles[static_cast<std::size_t>(4 * unit(rng)) % 4],
                              "grain " + std::to_string(i)));
  return out;
}

// The largest body force and the balance of a result, checked to kBalance.
void expectBalanced(const CapillaryResult& res, const std::string& what) {
  EXPECT_LE(res.balance.relativeForce, kBalance) << what;
  EXPECT_LE(res.balance.relativeTorque, kBalance) << what;
}

struct Tally {
  int scenes = 0, solves = 0, wet = 0, closed = 0;
  Real worstForce = 0, worstTorque = 0, worstClosure = 0;
  void add(const CapillaryResult& res) {
    ++solves;
    if (res.nMenisci > 0 || res.waterArea > 0) ++wet;
    closed += res.balance.closedChains;
    worstForce = std::max(worstForce, res.balance.relativeForce);
    worstTorque = std::max(worstTorque, res.balance.relativeTorque);
    worstClosure = std::max(worstClosure, res.balance.closureForce);
  }
  void print(const char* label) const {
    std::printf(
        "%s: %d scenes, %d solves (%d wet): worst net force %.2e, net torque %.2e of the largest; "
        "%d chains closed, largest closing change %.2e\n",
        label, scenes, solves, wet, worstForce, worstTorque, closed, worstClosure);
  }
};

TEST(ForceBalance, RandomClustersBalanceToRoundOff) {
  const Real size = 1e-4;
  std::mt19937 rng(20261222);
  Tally tally;
  for (int s = 0; s < 300; ++s) {
    const int count = 2 + s % 11;
    const auto bodies = randomCluster(rng, count, size);
    std::unique_ptr<CapillarySolver> solver;
    try {
      solver = std::make_unique<CapillarySolver>(bodies, CapillaryOptions{});
    } catch (const InputError&) {
      continue;  // an overlap beyond maxOverlap: not a configuration the solver accepts
    }
    ++tally.scenes;
    for (Real r : {0.05 * size, 0.15 * size, 0.4 * size, 1.0 * size}) {
      const CapillaryResult res = solver->solveRadius(r);
      tally.add(res);
      expectBalanced(res, "scene " + std::to_string(s) + ", r = " + std::to_string(r));
    }
  }
  tally.print("random clusters");
  EXPECT_GE(tally.scenes, 250);
}

TEST(ForceBalance, RandomWalledPackingsBalanceToRoundOff) {
  // Skeletons of the study's kind in a closed box of walls, touching along faces (contact cut)
  // or all apart (shrink cut), grains and walls of mixed contact angles, suction- and
  // volume-controlled.
  const Real d50 = 53e-6;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> unit(0, 1);
  const Real angles[] = {0, 4 * kPi / 180, 20 * kPi / 180, 60 * kPi / 180};
  Tally tally;
  for (int seed = 1; seed <= 6; ++seed) {
    const Real cu = seed % 2 ? 1.3 : 2.7, width = cu < 2 ? 0.3e-3 : 0.45e-3, height = width;
    SkeletonOptions o;
    o.width = width, o.height = height, o.porosity = 0.21 + 0.02 * (seed % 3);
    o.seed = static_cast<std::uint64_t>(seed);
    o.cut = seed % 4 == 0 ? GrainCut::Shrink : GrainCut::Contact;
    const Skeleton sk = generateSkeleton(GrainSizeDistribution::logNormal(d50, cu), o);
    std::vector<CapillaryBody> bodies;
    for (const auto& g : sk.grains)
      bodies.push_back(
          polygonBody(g, angles[static_cast<std::size_t>(4 * unit(rng)) % 3], "grain"));
    const Real t = 0.3 * width, wall = angles[static_cast<std::size_t>(4 * unit(rng)) % 4];
    bodies.push_back(polygonBody(scene::squareRing(-t, -t, width + t, 0), wall, "floor", true));
    bodies.push_back(polygonBody(scene::squareRing(-t, 0, 0, height), wall, "left", true));
    bodies.push_back(
        polygonBody(scene::squareRing(width, 0, width + t, height), wall, "right", true));
    bodies.push_back(
        polygonBody(scene::squareRing(0, height, width, height + t), wall, "lid", true));
    CapillaryOptions options;
    options.contactTolerance = 1e-6 * d50;
    options.domain = scene::squareRing(0, 0, width, height);
    const CapillarySolver solver(bodies, options);
    ++tally.scenes;
    for (Real r : {0.03 * d50, 0.08 * d50, 0.15 * d50, 0.3 * d50}) {
      const CapillaryResult res = solver.solveRadius(r);
      tally.add(res);
      expectBalanced(res, "seed " + std::to_string(seed) + ", r = " + std::to_string(r));
    }
    if (seed % 2) continue;  // every other skeleton also at a held water area
    const Real target = (0.2 + 0.6 * unit(rng)) * *solver.poreArea();
    const CapillaryResult held = solver.solveWaterArea(target);
    tally.add(held);
    expectBalanced(held, "seed " + std::to_string(seed) + ", water area " + std::to_string(target));
  }
  tally.print("random walled packings");
}

TEST(ForceBalance, BayWithCrossedInnerMenisciIsClosedByOneMeniscus) {
  // doc/theory.md Figure 4 below the filling radius: the inner menisci of 0-1 and 1-2 cross
  // (from r = 0.4368) while the bay still holds air. One meniscus from grain 0 to grain 2 closes
  // the water around grain 1's corner; it used to be left to the crossed arcs, which bound the
  // air with a cusp and carried no tension (29-31 % of the largest grain force unbalanced).
  const CapillarySolver solver(scene::bay(), CapillaryOptions{});
  for (Real r : {0.44, 0.5, 0.52}) {
    const CapillaryResult res = solver.solveRadius(r);
    expectBalanced(res, "r = " + std::to_string(r));
    EXPECT_EQ(res.balance.closedChains, 0) << "r = " << r;
    const bool spans = std::any_of(res.menisci.begin(), res.menisci.end(), [](const auto& m) {
      return std::min(m.body1, m.body2) == 0 && std::max(m.body1, m.body2) == 2;
    });
    EXPECT_TRUE(spans) << "r = " << r;
    // The arcs of the spanning meniscus have radius r and end on grains 0 and 2.
    for (const auto& m : res.menisci) {
      EXPECT_NEAR((m.point1 - m.centre).norm(), r, 1e-9 * r);
      EXPECT_NEAR((m.point2 - m.centre).norm(), r, 1e-9 * r);
    }
  }
}

TEST(ForceBalance, GrainReachingIntoABridgeFeelsSuctionOnItsWettedFaces) {
  // The scene of BridgeTopology.GrainReachingIntoABridgeIsNotCountedAsWater: the small square C
  // sticks 0.05 into the 0.1 gap of a pinned bridge. Its three faces in the water (0.05 + 0.1 +
  // 0.05) are wetted and A's face under C is not; the forces balance. (C's two side faces in
  // the water used to feel no suction, and A's face inside C did.)
  const Real h = 0.1, r = 0.3;
  const std::vector<CapillaryBody> bodies = {
      polygonBody(scene::squareRing(0, 0, 1, 1), 0, "A"),
      polygonBody(scene::squareRing(1 + h, 0, 2 + h, 1), 0, "B"),
      polygonBody(scene::squareRing(0.95, 0.45, 1.05, 0.55), 0, "C")};
  CapillaryOptions o;
  o.maxOverlap = 0.6;
  const CapillaryResult res = CapillarySolver(bodies, o).solveRadius(r);
  expectBalanced(res, "intruder");
  EXPECT_NEAR(res.bodies[2].wettedLength, 0.2, 1e-9);
  EXPECT_NEAR(res.bodies[0].wettedLength, 1.0 - 0.1, 1e-9);
  EXPECT_NEAR(res.bodies[1].wettedLength, 1.0, 1e-9);
}

TEST(ForceBalance, SuctionAcrossATouchingBandIsSharedByTheTwoBodies) {
  // A unit square and a quadrilateral B whose left face leans against the square's right face,
  // 0.2 and 0.5 of the contact tolerance away at the two ends of the contact (y = 0.5 and 1):
  // the water of each corner's half bridge ends across the band, and the suction on that
  // crossing goes half to each body. (Left out, it unbalanced the forces by 4e-6 of the largest.)
  const Real band = 1e-3;
  const std::vector<CapillaryBody> bodies = {polygonBody(scene::squareRing(0, 0, 1, 1), 0, "A"),
                                             polygonBody({Vec2(1 + 0.2 * band, 0.5), Vec2(2, 0.5),
                                                          Vec2(2, 1.5), Vec2(1 + 0.8 * band, 1.5)},
                                                         0, "B")};
  CapillaryOptions o;
  o.contactTolerance = band;
  for (Real r : {0.05, 0.2}) {
    const CapillaryResult res = CapillarySolver(bodies, o).solveRadius(r);
    EXPECT_EQ(res.nMenisci, 2) << "r = " << r;
    expectBalanced(res, "r = " + std::to_string(r));
    EXPECT_EQ(res.balance.closedChains, 0) << "r = " << r;
  }
}

}  // namespace
}  // namespace capnmm
