// SPDX-License-Identifier: MIT
// test_physical_cover.cpp: the physical cover of one convex grain: weights form a partition of
// unity, the elements tile the grain exactly, every element is weighted by the patches of its
// triangle's nodes, pieces meeting only at a node make separate patches; Case 1 counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "cover_fixtures.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

std::vector<ConvexPolygon> testGrains() {
  std::mt19937 rng(2024);
  return {square(0.13 * kR, -0.21 * kR, 2 * kR),
          regularPolygon(Vec2(0.3 * kR, 0.1 * kR), kR, 6, 0.2),
          randomConvexPolygon(rng, Vec2(-0.4 * kR, 0.7 * kR), kR, 11)};
}

TEST(PhysicalCover, WeightsFormPartitionOfUnity) {
  std::mt19937 rng(11);
  for (const auto& grain : testGrains())
    for (Real h : {0.23 * kR, 0.61 * kR}) {
      const PhysicalCover pc(coverFor(grain, h), grain);
      for (int i = 0; i < 300; ++i) {
        const Vec2 p = randomPointIn(rng, grain);
        const std::size_t e = pc.elementAt(p);
        ASSERT_NE(e, PhysicalCover::npos) << p.transpose();
        const auto w = pc.elements()[e].weights().values(p);
        EXPECT_NEAR(w.sum(), 1.0, 1e-12);
        EXPECT_GE(w.minCoeff(), -1e-12);  // inside its triangle
      }
    }
}

TEST(PhysicalCover, ElementAreasSumToTheGrainArea) {
  for (const auto& grain : testGrains())
    for (Real h : {0.11 * kR, 0.23 * kR, 0.61 * kR, 1.7 * kR, 5 * kR}) {
      const PhysicalCover pc(coverFor(grain, h), grain);
      EXPECT_NEAR(pc.area(), grain.area(), 1e-12 * grain.area()) << "h/R " << h / kR;
      for (const auto& e : pc.elements()) EXPECT_GT(e.area(), 0);
    }
}

TEST(PhysicalCover, EachElementIsWeightedByThePatchesOfItsTriangleNodes) {
  for (const auto& grain : testGrains()) {
    const Real h = 0.37 * kR;
    const PhysicalCover pc(coverFor(grain, h), grain);
    const auto& cover = pc.mathematicalCover();
    std::set<std::size_t> nodesUsed;
    for (std::size_t e = 0; e < pc.elements().size(); ++e) {
      const auto& el = pc.elements()[e];
      EXPECT_EQ(el.nodes(), cover.triangle(el.triangle()));
      std::set<std::size_t> distinct(el.patches().begin(), el.patches().end());
      EXPECT_EQ(distinct.size(), 3u);
      for (int k = 0; k < 3; ++k) {
        const auto& patch = pc.patches()[el.patches()[k]];
        EXPECT_EQ(patch.node, el.nodes()[k]);
        EXPECT_NE(std::find(patch.elements.begin(), patch.elements.end(), e), patch.elements.end());
        nodesUsed.insert(el.nodes()[k]);
      }
      // The piece lies in its triangle and the weight of node k is 1 there.
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(el.weights().value(k, cover.node(el.nodes()[k])), 1.0, 1e-12);
    }
    // A convex grain meets each hexagonal patch in one connected piece: one physical patch per
    // mesh node whose star meets the grain.
    EXPECT_EQ(pc.patches().size(), nodesUsed.size());
    EXPECT_EQ(pc.dofCount(), 2 * pc.patches().size());
  }
}

TEST(PhysicalCover, GrainInsideOneTriangleHasThreePatchesAndOneElement) {
  const Real h = 10 * kR;
  const auto grain = regularPolygon(Vec2(0, 0), 0.5 * kR, 5);
  // Put the grain well inside one triangle by covering a larger box.
  const MathematicalCover cover({Vec2(-4 * kR, -3 * kR), Vec2(kR, kR)}, h);
  const PhysicalCover pc(cover, grain);
  EXPECT_EQ(pc.counts().manifoldElements, 1u);
  EXPECT_EQ(pc.counts().physicalPatches, 3u);
  EXPECT_NEAR(pc.area(), grain.area(), 1e-12 * grain.area());
}

TEST(PhysicalCover, GrainEqualToANodeStarHasSixWholeElementsAndSevenPatches) {
  // Every grain edge on a mesh line, every grain vertex on a mesh node: the clipped slivers of
  // the neighbouring triangles vanish and the star's six triangles are the elements.
  const Real h = 0.5 * kR;
  const MathematicalCover cover({Vec2(0, 0), Vec2(3 * kR, 3 * kR)}, h);
  const std::size_t centre = 2 * cover.columns() + 3;
  std::vector<Vec2> hexagon;
  for (int k = 0; k < 6; ++k) hexagon.push_back(cover.node(centre) + h * unitAt(k * kPi / 3));
  const ConvexPolygon grain(hexagon, "star");
  const PhysicalCover pc(cover, grain);
  EXPECT_EQ(pc.counts().manifoldElements, 6u);
  EXPECT_EQ(pc.counts().physicalPatches, 7u);
  EXPECT_NEAR(pc.area(), 1.5 * std::sqrt(3.0) * h * h, 1e-12 * h * h);
  for (const auto& e : pc.elements())
    EXPECT_NEAR(e.area(), std::sqrt(3.0) / 4 * h * h, 1e-12 * h * h);
}

TEST(PhysicalCover, PiecesMeetingOnlyAtANodeFormSeparatePatches) {
  // Two pieces in the two triangles sharing edge n-m, each a small triangle at node n that
  // touches the shared edge only at n: the node and m get one patch per piece.
  const Real h = kR;
  const MathematicalCover cover({Vec2(0, 0), Vec2(3 * kR, 3 * kR)}, h);
  // Strip 0, cell 1: up triangle t = 2 and down triangle t = 3 share the edge (b1, t0).
  const std::size_t tUp = 2, tDown = 3;
  const auto up = cover.triangle(tUp), down = cover.triangle(tDown);
  const auto vu = cover.triangleVertices(tUp), vd = cover.triangleVertices(tDown);
  const std::size_t n = up[1];  // b1, shared with the down triangle's vertex 0
  ASSERT_EQ(down[0], n);
  const Vec2 P = cover.node(n);
  // Small triangle at P: along the edge to `along` (not the shared one) and towards the midpoint
  // of the opposite edge; it meets the shared edge only at P.
  const auto cornerPiece = [&](const Vec2& along, const Vec2& other) {
    const Real eps = 0.1;
    std::vector<Vec2> piece = {P, P + eps * (along - P), P + eps * (0.5 * (along + other) - P)};
    if (signedArea(piece) < 0) std::reverse(piece.begin(), piece.end());
    return piece;
  };
  const std::vector<Vec2> pieceUp = cornerPiece(vu[0], vu[2]);    // up = (b0, b1, t0)
  const std::vector<Vec2> pieceDown = cornerPiece(vd[1], vd[2]);  // down = (b1, t1, t0)
  std::vector<ManifoldElement> separate;
  separate.emplace_back(tUp, up, vu, pieceUp);
  separate.emplace_back(tDown, down, vd, pieceDown);
  const PhysicalCover apart(cover, separate);
  EXPECT_EQ(apart.counts().manifoldElements, 2u);
  EXPECT_EQ(apart.counts().physicalPatches, 6u);  // n and m twice, the other two nodes once
  // The whole triangles are connected along the shared edge: 4 nodes, 4 patches.
  std::vector<ManifoldElement> joined;
  joined.emplace_back(tUp, up, vu, std::vector<Vec2>(vu.begin(), vu.end()));
  joined.emplace_back(tDown, down, vd, std::vector<Vec2>(vd.begin(), vd.end()));
  EXPECT_EQ(PhysicalCover(cover, joined).counts().physicalPatches, 4u);
}

TEST(PhysicalCover, GrainReachingOutsideTheCoverIsRejected) {
  const auto grain = square(0, 0, kR);
  const MathematicalCover cover({Vec2(0, 0), Vec2(0.5 * kR, 0.5 * kR)}, 0.1 * kR);
  expectInputError([&] { PhysicalCover(cover, grain); }, "grain");
  expectInputError([&] { physicalCovers(cover, {grain}); }, "grains[0]");
}

// The paper's Case 1: four regular 36-gons of circumradius R = 0.01 mm at (+-R, +-R), vertex 0 at
// angle 0 (neighbours touch vertex to vertex); one mesh over the cluster's bounding box. The
// paper reports 319 physical patches and 364 manifold elements for its (unstated) mesh; the
// counts depend on h and on the mesh's placement, so they are printed, not asserted.
TEST(PhysicalCover, CaseOneCountsForSeveralSpacings) {
  std::vector<ConvexPolygon> grains;
  for (const Vec2& c : {Vec2(-kR, -kR), Vec2(kR, -kR), Vec2(kR, kR), Vec2(-kR, kR)})
    grains.push_back(regularPolygon(c, kR, 36));
  const Aabb box{Vec2(-2 * kR, -2 * kR), Vec2(2 * kR, 2 * kR)};
  std::printf("Case 1 (four 36-gons, R = 0.01 mm), mesh anchored at the cluster's box:\n");
  std::printf("  %8s %10s %10s %10s   per grain (patches/elements)\n", "h/R", "h [m]", "patches",
              "elements");
  for (Real hr : {1.0, 0.5, 0.4, 1.0 / 3, 0.3, 0.27, 0.25}) {
    const Real h = hr * kR;
    const MathematicalCover cover(box, h);
    const auto covers = physicalCovers(cover, grains);
    const CoverCounts total = totalCounts(covers);
    std::printf("  %8.4f %10.3e %10zu %10zu  ", hr, h, total.physicalPatches,
                total.manifoldElements);
    CoverCounts sum;
    for (std::size_t g = 0; g < covers.size(); ++g) {
      const auto& pc = covers[g];
      std::printf(" %zu/%zu", pc.counts().physicalPatches, pc.counts().manifoldElements);
      EXPECT_GE(pc.counts().physicalPatches, 3u);
      EXPECT_NEAR(pc.area(), grains[g].area(), 1e-12 * grains[g].area());
      // At least as many elements as whole triangles the area needs; each element has 3 patches.
      EXPECT_GE(Real(pc.counts().manifoldElements),
                grains[g].area() / (std::sqrt(3.0) / 4 * h * h));
      EXPECT_LE(pc.counts().physicalPatches, 3 * pc.counts().manifoldElements);
      sum += pc.counts();
    }
    std::printf("\n");
    // Touching grains 0 and 1 have mesh nodes in common, yet each has its own patches there.
    std::set<std::size_t> nodes0, shared;
    for (const auto& patch : covers[0].patches()) nodes0.insert(patch.node);
    for (const auto& patch : covers[1].patches())
      if (nodes0.count(patch.node)) shared.insert(patch.node);
    EXPECT_FALSE(shared.empty());
    EXPECT_EQ(sum.physicalPatches, total.physicalPatches);
    EXPECT_EQ(sum.manifoldElements, total.manifoldElements);
  }
}

}  // namespace
}  // namespace capnmm
