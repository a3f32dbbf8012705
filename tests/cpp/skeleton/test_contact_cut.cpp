// SPDX-License-Identifier: MIT
// test_contact_cut.cpp: a cell cut by moving its free edges inward has exactly the asked area, is
// convex and inside the cell, keeps its fixed edges on the cell edges with their labels, moves
// the free ones by one common offset, and puts back a free edge that would end up short.
#include <gtest/gtest.h>

#include <limits>

#include "geometry/convex_polygon.hpp"
#include "skeleton/contact_cut.hpp"

namespace capnmm {
namespace {

// Signed distance of p from the line through a and b (positive on the right, outside).
Real outside(const Vec2& p, const Vec2& a, const Vec2& b) {
  return cross(p - a, b - a) / (b - a).norm();
}

void expectValidCut(const PowerCell& cell, const std::vector<char>& fixed, const CutGrain& g,
                    Real area) {
  const ConvexPolygon polygon(g.vertices, "cut");  // throws unless convex
  EXPECT_EQ(polygon.size(), g.vertices.size()) << "collinear or repeated vertex";
  EXPECT_NEAR(signedArea(g.vertices), area, 1e-13 * area);
  ASSERT_EQ(g.edges.size(), g.vertices.size());
  const std::size_t n = cell.vertices.size();
  for (std::size_t k = 0; k < g.vertices.size(); ++k) {
    const Vec2 &p = g.vertices[k], &q = g.vertices[(k + 1) % g.vertices.size()];
    // Inside every fixed edge, at least the offset inside every free one.
    for (std::size_t e = 0; e < n; ++e)
      EXPECT_LE(outside(p, cell.vertices[e], cell.vertices[(e + 1) % n]),
                (fixed[e] ? 0 : -g.offset) + 1e-15);
    if (g.edges[k] == kCutEdge) continue;
    // A labelled edge lies on the fixed cell edge with that label.
    const auto e = static_cast<std::size_t>(
        std::find(cell.neighbours.begin(), cell.neighbours.end(), g.edges[k]) -
        cell.neighbours.begin());
    ASSERT_LT(e, n) << "label " << g.edges[k];
    EXPECT_TRUE(fixed[e]) << "a free edge kept its place";
    const Vec2 &a = cell.vertices[e], &b = cell.vertices[(e + 1) % n];
    EXPECT_LE(std::abs(outside(p, a, b)), 1e-15);
    EXPECT_LE(std::abs(outside(q, a, b)), 1e-15);
    EXPECT_GT((q - p).dot(b - a), 0);
  }
}

TEST(ContactCut, SquareKeepsTwoOppositeEdgesAndMovesTheOthers) {
  const PowerCell cell{{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, {10, 11, 12, 13}};
  const std::vector<char> fixed{1, 0, 1, 0};
  const CutGrain g = contactCut(cell, fixed, 0.8, 0.05);
  expectValidCut(cell, fixed, g, 0.8);
  // Two opposite sides moved in by h: area 1 - 2h, and the kept sides are 1 - 2h long.
  EXPECT_NEAR(g.offset, 0.1, 1e-14);
  EXPECT_EQ(g.vertices.size(), 4u);
  EXPECT_EQ(std::count(g.edges.begin(), g.edges.end(), 10), 1);
  EXPECT_EQ(std::count(g.edges.begin(), g.edges.end(), 12), 1);
  EXPECT_EQ(std::count(g.edges.begin(), g.edges.end(), kCutEdge), 2);
}

TEST(ContactCut, WholeCellWhenTheAreaIsNotSmaller) {
  const PowerCell cell{{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, {1, 2, 3}};
  const CutGrain g = contactCut(cell, {1, 0, 0}, 0.5, 0.05);
  EXPECT_EQ(g.vertices, cell.vertices);
  EXPECT_EQ(g.edges, cell.neighbours);
}

// Shortest edge made by the cut (a moved edge), infinity if none.
Real shortestMovedEdge(const CutGrain& g) {
  Real shortest = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0, n = g.vertices.size(); k < n; ++k)
    if (g.edges[k] == kCutEdge)
      shortest = std::min(shortest, (g.vertices[(k + 1) % n] - g.vertices[k]).norm());
  return shortest;
}

TEST(ContactCut, IrregularCellsHaveNoShortMovedEdge) {
  // Hexagons of varying shape with two or three fixed edges, cut to 70-90 % of their area:
  // without the rule some moved edges come out shorter than 0.9, with it none does.
  int shortWithout = 0;
  for (int t = 0; t < 40; ++t) {
    PowerCell cell;
    for (int k = 0; k < 6; ++k) {
      const Real angle = 0.37 * t + k * kPi / 3 + 0.25 * std::sin(1.7 * t + k);
      const Real r = 1 + 0.2 * std::cos(2.3 * t + 1.1 * k);
      cell.vertices.emplace_back(r * std::cos(angle), r * std::sin(angle));
      cell.neighbours.push_back(k);
    }
    std::vector<char> fixed(6, 0);
    fixed[t % 6] = fixed[(t + 2) % 6] = 1;
    if (t % 2) fixed[(t + 3) % 6] = 1;
    const Real area = (0.7 + 0.005 * t) * signedArea(cell.vertices);
    SCOPED_TRACE(t);
    shortWithout += shortestMovedEdge(contactCut(cell, fixed, area, 0)) < 0.9;
    const CutGrain g = contactCut(cell, fixed, area, 0.9);
    std::vector<char> kept = fixed;  // edges put back are fixed for the validity check
    for (int label : g.edges)
      if (label >= 0) kept[static_cast<std::size_t>(label)] = 1;
    expectValidCut(cell, kept, g, area);
    EXPECT_GE(shortestMovedEdge(g), 0.9);
  }
  EXPECT_GT(shortWithout, 0);
}

}  // namespace
}  // namespace capnmm
