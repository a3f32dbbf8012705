// SPDX-License-Identifier: MIT
// test_contact_detection.cpp: the grid broad phase plus narrow phase finds exactly the contacts
// of the all-pairs (N^2) search, in the same order, on a jittered packing of rotated squares.
#include <gtest/gtest.h>

#include <random>

#include "contact/contact_detection.hpp"
#include "contact_fixtures.hpp"

namespace capnmm {
namespace {

using namespace contact_test;

TEST(ContactDetection, GridMatchesAllPairs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> jitter(-0.08, 0.08), angle(-0.3, 0.3);
  std::vector<std::vector<Vec2>> bodies;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 10; ++j)
      bodies.push_back(moved(rectangle(-0.5, -0.5, 1, 1), angle(rng),
                             Vec2(1.02 * i + jitter(rng), 1.02 * j + jitter(rng))));
  for (Real reach : {0.0, 0.05}) {
    Ig2_Polygon_Polygon_VertexEdgeGeom ig;
    ig.reach = reach;
    std::vector<VertexEdgeGeom> brute;
    for (std::size_t i = 0; i < bodies.size(); ++i)
      for (std::size_t j = i + 1; j < bodies.size(); ++j) {
        const auto c = ig(bodies[i], static_cast<int>(i), bodies[j], static_cast<int>(j));
        brute.insert(brute.end(), c.begin(), c.end());
      }
    const auto grid = detectContacts(bodies, ig);
    ASSERT_GT(brute.size(), 20u);
    ASSERT_EQ(grid.size(), brute.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      EXPECT_EQ(grid[k].vertexBody, brute[k].vertexBody);
      EXPECT_EQ(grid[k].vertexIndex, brute[k].vertexIndex);
      EXPECT_EQ(grid[k].edgeBody, brute[k].edgeBody);
      EXPECT_EQ(grid[k].edgeIndex, brute[k].edgeIndex);
      EXPECT_EQ(grid[k].gap, brute[k].gap);
    }
    std::printf("contact detection: reach %.2f m, %zu contacts among %zu bodies\n", reach,
                grid.size(), bodies.size());
  }
}

}  // namespace
}  // namespace capnmm
