// SPDX-License-Identifier: MIT
// test_power_diagram.cpp: the clipped power diagram tiles the box, each cell holds exactly the
// points of least power distance to its site, neighbour labels are mutual, and the weight fit
// reaches prescribed cell areas.
#include <gtest/gtest.h>

#include "skeleton/power_diagram.hpp"
#include "skeleton/power_weight_fit.hpp"
#include "skeleton/seeded_random.hpp"

namespace capnmm {
namespace {

const Aabb kBox{Vec2(0, 0), Vec2(2, 1)};

std::vector<Vec2> randomSites(std::size_t n, std::uint64_t seed) {
  SeededRandom rng(seed);
  std::vector<Vec2> p(n);
  for (Vec2& q : p) {
    const Real x = rng.uniform(), y = rng.uniform();
    q = Vec2(2 * x, y);
  }
  return p;
}

Real power(const Vec2& x, const Vec2& p, Real w) { return (x - p).squaredNorm() - w; }

TEST(PowerDiagram, CellsTileTheBoxAndHoldTheirPointsOfLeastPower) {
  const auto sites = randomSites(150, 7);
  SeededRandom rng(8);
  std::vector<Real> w(sites.size());
  for (Real& x : w) x = 0.01 * rng.uniform();
  const auto cells = powerDiagram(sites, w, kBox);
  Real total = 0;
  for (const auto& c : cells) total += cellArea(c);
  EXPECT_NEAR(total, 2.0, 1e-12);
  // Every vertex of cell i has power to site i no larger than to any other site.
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (const Vec2& v : cells[i].vertices)
      for (std::size_t j = 0; j < sites.size(); ++j)
        EXPECT_LE(power(v, sites[i], w[i]), power(v, sites[j], w[j]) + 1e-12) << i << " " << j;
}

TEST(PowerDiagram, NeighbourLabelsAreMutualAndSharedEdgesAgree) {
  const auto sites = randomSites(80, 3);
  const std::vector<Real> w(sites.size(), 0);
  const auto cells = powerDiagram(sites, w, kBox);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    ASSERT_EQ(c.vertices.size(), c.neighbours.size());
    for (std::size_t k = 0; k < c.vertices.size(); ++k) {
      const int j = c.neighbours[k];
      const Vec2 a = c.vertices[k], b = c.vertices[(k + 1) % c.vertices.size()];
      if (j < 0) {  // on the box boundary
        const bool onSide = std::abs(a.x() - b.x()) < 1e-12 || std::abs(a.y() - b.y()) < 1e-12;
        EXPECT_TRUE(onSide);
        continue;
      }
      const auto& o = cells[static_cast<std::size_t>(j)];
      if ((b - a).norm() < 1e-12) continue;
      bool back = false;
      for (std::size_t m = 0; m < o.vertices.size(); ++m)
        back = back || o.neighbours[m] == static_cast<int>(i);
      EXPECT_TRUE(back) << i << " " << j;
      // Voronoi edge: its midpoint is equidistant from both sites.
      const Vec2 mid = 0.5 * (a + b);
      EXPECT_NEAR((mid - sites[i]).norm(), (mid - sites[static_cast<std::size_t>(j)]).norm(),
                  1e-12);
    }
  }
}

TEST(PowerWeightFit, CellsReachPrescribedUnequalAreas) {
  const auto sites = randomSites(200, 11);
  SeededRandom rng(12);
  std::vector<Real> targets(sites.size());
  Real sum = 0;
  for (Real& t : targets) sum += (t = 1 + 9 * rng.uniform());  // a 10:1 spread of areas
  for (Real& t : targets) t *= 2.0 / sum;
  const auto fit =
      fitPowerWeights(sites, targets, kBox, std::vector<Real>(sites.size(), 0), 1e-10, 100);
  EXPECT_LT(fit.maxRelativeError, 1e-10);
  EXPECT_LT(fit.iterations, 40);
  for (std::size_t i = 0; i < sites.size(); ++i)
    EXPECT_NEAR(cellArea(fit.cells[i]), targets[i], 1e-10 * targets[i]);
}

}  // namespace
}  // namespace capnmm
