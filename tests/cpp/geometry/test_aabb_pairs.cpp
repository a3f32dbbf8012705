// SPDX-License-Identifier: MIT
// The flat-grid pair search returns exactly the pairs of overlapping boxes (checked against
// testing all pairs), with large boxes, touching boxes, and the AabbGrid fallback.
#include <gtest/gtest.h>

#include <random>

#include "geometry/aabb_pairs.hpp"

namespace capnmm {
namespace {

std::vector<std::pair<int, int>> allPairs(const std::vector<Aabb>& boxes) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].overlaps(boxes[j])) out.emplace_back(int(i), int(j));
  return out;
}

TEST(AabbPairs, MatchAllPairsOnRandomLayoutsWithWallsAndTouchingBoxes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(0, 1);
  for (int layout = 0; layout < 200; ++layout) {
    std::vector<Aabb> boxes;
    const int n = 2 + layout % 150;
    for (int i = 0; i < n; ++i) {
      const Vec2 lo(20 * u(rng), 20 * u(rng));
      boxes.push_back({lo, lo + Vec2(0.5 + u(rng), 0.5 + u(rng))});
    }
    if (layout % 3 == 0) boxes.push_back({{-1, -1}, {21, 0.2}});  // a floor under everything
    if (layout % 5 == 0) boxes.push_back(boxes[0]);               // an identical box
    if (layout % 7 == 0) {                                        // touching exactly
      const Aabb& a = boxes[1];
      boxes.push_back({{a.hi.x(), a.lo.y()}, {a.hi.x() + 1, a.hi.y()}});
    }
    if (layout == 11)  // more than 64 large boxes: the AabbGrid fallback
      for (int k = 0; k < 70; ++k) boxes.push_back({{-5.0 + k, -5}, {40.0 + k, -4}});
    EXPECT_EQ(overlappingBoxPairs(boxes), allPairs(boxes)) << "layout " << layout;
  }
  EXPECT_TRUE(overlappingBoxPairs({}).empty());
  EXPECT_TRUE(overlappingBoxPairs({Aabb{{0, 0}, {1, 1}}}).empty());
}

}  // namespace
}  // namespace capnmm
