// SPDX-License-Identifier: MIT
// test_vertex_edge_geom.cpp: the vertex-edge narrow phase against closed-form geometry: a vertex
// pushed into an edge (any rigid placement), face-to-face squares (two contacts at the overlap
// ends, w = -delta), angle-angle corners, detection distance, bad input.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "contact_fixtures.hpp"
#include "core/errors.hpp"

namespace capnmm {
namespace {

using namespace contact_test;
constexpr Real kTol = 1e-12;  // [m], round-off on unit-size polygons

// A square standing on a vertex (a diamond of half-diagonal h) pushed delta into the top edge of
// the unit square, the whole scene then rotated by `angle` and shifted.
TEST(VertexEdgeGeom, VertexIntoEdgeClosedForm) {
  const Real delta = 1e-3, h = 0.3;
  for (Real angle : {0.0, 0.7, -2.1}) {
    const Vec2 shift(3.2, -1.4);
    const auto b = moved(rectangle(0, 0, 1, 1), angle, shift);
    const Vec2 tip(0.4, 1 - delta);
    const auto a =
        moved({tip, tip + Vec2(h, h), tip + Vec2(0, 2 * h), tip + Vec2(-h, h)}, angle, shift);
    const auto c = Ig2_Polygon_Polygon_VertexEdgeGeom{}(a, 7, b, 3);
    ASSERT_EQ(c.size(), 1u);
    const VertexEdgeGeom& g = c[0];
    EXPECT_EQ(g.vertexBody, 7);
    EXPECT_EQ(g.vertexIndex, 0);
    EXPECT_EQ(g.edgeBody, 3);
    EXPECT_EQ(g.edgeIndex, 2);  // top edge, from (1, 1) to (0, 1)
    EXPECT_EQ(g.kind, ContactKind::AngleEdge);
    EXPECT_NEAR(g.gap, -delta, kTol);
    EXPECT_NEAR(g.t, 0.6, kTol);
    EXPECT_NEAR((g.normal - rotate(Vec2(0, 1), angle)).norm(), 0, kTol);
    EXPECT_NEAR((g.point - (rotate(Vec2(0.4, 1 - delta / 2), angle) + shift)).norm(), 0, kTol);
    EXPECT_EQ(g.length, 0);
  }
}

// Unit square A and unit square B above it, shifted right by s, overlapping by delta. s = 0.2:
// vertex (1, 1) of A on B's bottom edge and vertex (s, 1 - delta) of B on A's top edge. s = 0:
// the overlap ends are mutual corners, A's vertices (1, 1) and (0, 1) are kept.
TEST(VertexEdgeGeom, EdgeEdgeGivesTwoContactsAtOverlapEnds) {
  const Real delta = 2e-3;
  struct Expected {
    int vertexBody, vertexIndex, edgeIndex;
    Real x, normalY;
  };
  for (Real s : {0.2, 0.0}) {
    const auto c = Ig2_Polygon_Polygon_VertexEdgeGeom{}(rectangle(0, 0, 1, 1), 0,
                                                        rectangle(s, 1 - delta, 1, 1), 1);
    const std::vector<Expected> expected =
        s > 0 ? std::vector<Expected>{{0, 2, 0, 1, -1}, {1, 0, 2, s, 1}}
              : std::vector<Expected>{{0, 2, 0, 1, -1}, {0, 3, 0, 0, -1}};
    ASSERT_EQ(c.size(), 2u) << "s = " << s;
    for (std::size_t k = 0; k < 2; ++k) {
      const VertexEdgeGeom& g = c[k];
      const Expected& e = expected[k];
      EXPECT_EQ(g.vertexBody, e.vertexBody);
      EXPECT_EQ(g.vertexIndex, e.vertexIndex);
      EXPECT_EQ(g.edgeBody, 1 - e.vertexBody);
      EXPECT_EQ(g.edgeIndex, e.edgeIndex);
      EXPECT_EQ(g.kind, ContactKind::EdgeEdge);
      EXPECT_NEAR(g.gap, -delta, kTol);
      EXPECT_NEAR(g.length, 0.5 * (1 - s), kTol);
      EXPECT_NEAR((g.normal - Vec2(0, e.normalY)).norm(), 0, kTol);
      EXPECT_NEAR((g.point - Vec2(e.x, 1 - delta / 2)).norm(), 0, kTol);
    }
  }
}

// Two regular 36-gons stacked flat on flat (vertex 0 at 5 deg, so edges face up and down),
// pressed delta together, the upper one slipped by s along the flats: the flats' ends nearly
// coincide, yet both contacts are the flats' (normal vertical, gap -delta). For s tan(10 deg) <
// delta an end vertex is marginally nearer the corner's sloping edge, which once tilted these
// contacts by 10 deg and turned friction phi into phi - 10 deg.
TEST(VertexEdgeGeom, FlatsSlippedByAHairKeepTheirFlatNormal) {
  const Real delta = 1e-9, inradius = std::cos(kPi / 36);
  std::vector<Vec2> gon;
  for (int k = 0; k < 36; ++k) gon.push_back(unitAt(kPi / 36 + k * kPi / 18));
  for (Real s : {1e-11, -1e-11, 1e-10, -1e-10, 1e-7, -1e-7}) {
    const auto upper = moved(gon, 0, Vec2(s, 2 * inradius - delta));
    const auto c = Ig2_Polygon_Polygon_VertexEdgeGeom{}(gon, 0, upper, 1);
    ASSERT_EQ(c.size(), 2u) << "s = " << s;
    for (const VertexEdgeGeom& g : c) {
      EXPECT_EQ(g.kind, ContactKind::EdgeEdge) << "s = " << s;
      EXPECT_NEAR(std::abs(g.normal.y()), 1, kTol) << "s = " << s;
      EXPECT_NEAR(g.gap, -delta, kTol) << "s = " << s;
    }
  }
}

// The same flats slipping on: at each end of the overlap the kept contact is the vertex whose
// foot lies on the other flat, whatever round-off-sized difference in depth the two end
// vertices have; so the contacts (and their shear histories) stay the same while the slip grows.
// Keeping the deeper of the two made the choice flip with noise and reset the friction.
TEST(VertexEdgeGeom, SlippingFlatsKeepTheSameContacts) {
  const Real delta = 1e-9, inradius = std::cos(kPi / 36);
  std::vector<Vec2> gon;
  for (int k = 0; k < 36; ++k) gon.push_back(unitAt(kPi / 36 + k * kPi / 18));
  for (Real sign : {1.0, -1.0}) {
    std::set<std::tuple<int, int, int, int>> first;
    for (int step = 1; step <= 6; ++step) {
      auto upper = moved(gon, 0, Vec2(sign * step * 1e-10, 2 * inradius - delta));
      const Real tilt = (step % 2 ? 1 : -1) * 1e-13;  // depth noise at the ends, +-1e-13
      for (auto& v : upper) v.y() += tilt * v.x();
      std::set<std::tuple<int, int, int, int>> keys;
      for (const VertexEdgeGeom& g : Ig2_Polygon_Polygon_VertexEdgeGeom{}(gon, 0, upper, 1)) {
        keys.insert({g.vertexBody, g.vertexIndex, g.edgeBody, g.edgeIndex});
        EXPECT_GE(g.tangentialPosition, 0) << "foot beyond the edge, step " << step;
        EXPECT_LE(g.tangentialPosition, g.edgeLength) << "foot beyond the edge, step " << step;
      }
      ASSERT_EQ(keys.size(), 2u);
      if (step == 1) first = keys;
      EXPECT_EQ(keys, first) << "slip " << sign * step << "e-10: the contacts changed";
    }
  }
}

// A triangle with a 60-degree corner at (1 - e, 1 - e), symmetric about the diagonal, against
// the corner (1, 1) of the unit square: one angle-angle contact, the shallower of the two
// mutual vertex contacts: vertex (1, 1) at depth sqrt(2) e sin(30 deg) in the triangle.
TEST(VertexEdgeGeom, AngleAngleCornersGiveOneContact) {
  const Real e = 1e-3, len = 2;
  const Vec2 v0(1 - e, 1 - e);
  const std::vector<Vec2> tri = {v0, v0 + len * unitAt(kPi / 12), v0 + len * unitAt(5 * kPi / 12)};
  const auto c = Ig2_Polygon_Polygon_VertexEdgeGeom{}(rectangle(0, 0, 1, 1), 0, tri, 1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::AngleAngle);
  EXPECT_EQ(c[0].vertexBody, 0);
  EXPECT_EQ(c[0].vertexIndex, 2);
  EXPECT_EQ(c[0].edgeBody, 1);
  EXPECT_EQ(c[0].edgeIndex, 0);
  EXPECT_NEAR(c[0].gap, -std::sqrt(2.0) * e * 0.5, kTol);
}

TEST(VertexEdgeGeom, SeparatedBeyondReachGivesNothing) {
  const Real gap = 0.1;
  const auto a = rectangle(0, 0, 1, 1);
  const auto b = rectangle(0.2, 1 + gap, 1, 1);
  Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  EXPECT_TRUE(ig(a, 0, b, 1).empty());
  ig.reach = 0.05;
  EXPECT_TRUE(ig(a, 0, b, 1).empty());
  ig.reach = 0.15;
  const auto c = ig(a, 0, b, 1);
  ASSERT_EQ(c.size(), 2u);
  for (const auto& g : c) EXPECT_NEAR(g.gap, gap, kTol);
}

// Swapping the two polygons (generic placement, no ties) gives the same contacts.
TEST(VertexEdgeGeom, SwappingTheBodiesGivesTheSameContacts) {
  const auto a = moved(rectangle(-0.5, -0.5, 1, 1), 0.17, Vec2(0, 0));
  const auto b = moved(rectangle(-0.5, -0.5, 1, 1), -0.35, Vec2(0.3, 0.97));
  const Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  auto keys = [](const std::vector<VertexEdgeGeom>& c) {
    std::set<std::tuple<int, int, int, int>> k;
    for (const auto& g : c) k.insert({g.vertexBody, g.vertexIndex, g.edgeBody, g.edgeIndex});
    return k;
  };
  const auto ab = ig(a, 0, b, 1), ba = ig(b, 1, a, 0);
  EXPECT_FALSE(ab.empty());
  EXPECT_EQ(keys(ab), keys(ba));
}

TEST(VertexEdgeGeom, BadInputNamesTheField) {
  const auto a = rectangle(0, 0, 1, 1);
  auto expectField = [&](Ig2_Polygon_Polygon_VertexEdgeGeom ig, const std::vector<Vec2>& b,
                         const std::string& field) {
    try {
      ig(a, 0, b, 1);
      ADD_FAILURE() << "no InputError for " << field;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(field), std::string::npos) << err.what();
    }
  };
  Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  expectField(ig, {Vec2(0, 0), Vec2(1, 0)}, "polygon_b");
  ig.reach = -1;
  expectField(ig, a, "reach");
  ig = {};
  ig.parallelTolerance = 2;
  expectField(ig, a, "parallel_tolerance");
  ig = {};
  ig.cornerTolerance = -0.1;
  expectField(ig, a, "corner_tolerance");
}

// A flat triangle lying 1e-3 deep across the top edge of the unit square, its apex 1e-3 above
// it: the apex's bisector points up, away from the top edge, so the only edge that "faces" it
// is the square's far (bottom) edge. The apex must not be paired with that edge (a false
// penetration of 1.001); every contact lies at the top edge, at most 1e-3 deep.
TEST(VertexEdgeGeom, OutsideVertexTurnedAwayIsNotPairedWithTheFarSide) {
  Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  ig.reach = 0.01;
  const std::vector<Vec2> sliver{{0.3, 0.999}, {0.7, 0.999}, {0.5, 1.001}};
  const auto c = ig(rectangle(0, 0, 1, 1), 0, sliver, 1);
  bool apex = false;
  for (const VertexEdgeGeom& g : c) {
    EXPECT_GE(g.gap, -1e-3 - kTol);
    if (g.vertexBody == 1 && g.vertexIndex == 2) {
      apex = true;
      EXPECT_EQ(g.edgeIndex, 2);  // the top edge
      EXPECT_NEAR(g.gap, 1e-3, kTol);
    }
  }
  EXPECT_TRUE(apex);
}

}  // namespace
}  // namespace capnmm
