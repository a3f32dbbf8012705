// SPDX-License-Identifier: MIT
// test_point_force_transfer.cpp: a point force transferred to the patch DOFs through the
// partition-of-unity weights keeps its resultant and its moment exactly (linear weights:
// sum_k w_k(p) X_k = p); the deformed boundary follows a linear displacement field exactly; a
// contact force moves no net force between the two grains.
#include <gtest/gtest.h>

#include <random>

#include "cover/cover_fixtures.hpp"
#include "dynamics/contact_transfer.hpp"
#include "dynamics/deformed_boundary.hpp"
#include "dynamics/point_weights.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

/// Sum of the patch forces of a DOF vector [N/m].
Vec2 resultant(const Eigen::VectorXd& f) {
  Vec2 s(0, 0);
  for (Eigen::Index i = 0; i + 1 < f.size(); i += 2) s += Vec2(f[i], f[i + 1]);
  return s;
}

TEST(PointForceTransfer, ResultantAndMomentAreExact) {
  std::mt19937 rng(7);
  const ConvexPolygon grain = randomConvexPolygon(rng, Vec2(0.3 * kR, -0.2 * kR), kR, 11);
  const PhysicalCover pc(coverFor(grain, 0.3 * kR), grain);
  std::uniform_real_distribution<Real> unit(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p = randomPointIn(rng, grain);
    const Vec2 F(unit(rng), unit(rng));
    Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pc.dofCount()));
    addPointForce(pc, p, F, f);
    Vec2 sum(0, 0);
    Real moment = 0;
    for (std::size_t k = 0; k < pc.patches().size(); ++k) {
      const Vec2 fk(f[static_cast<Eigen::Index>(2 * k)], f[static_cast<Eigen::Index>(2 * k + 1)]);
      sum += fk;
      moment += cross(pc.patches()[k].position, fk);
    }
    EXPECT_LE((sum - F).norm(), 1e-12 * F.norm());
    EXPECT_LE(std::abs(moment - cross(p, F)), 1e-12 * p.norm() * F.norm());
  }
}

TEST(PointForceTransfer, PointOutsideTheGrainThrows) {
  const ConvexPolygon grain = square(0, 0, 2 * kR);
  const PhysicalCover pc(coverFor(grain, 0.45 * kR), grain);
  EXPECT_THROW(pointWeights(pc, Vec2(3 * kR, kR)), std::out_of_range);
}

TEST(DeformedBoundary, FollowsALinearFieldExactly) {
  const ConvexPolygon grain = regularPolygon(Vec2(0.1 * kR, 0.2 * kR), kR, 7, 0.3);
  const PhysicalCover pc(coverFor(grain, 0.35 * kR), grain);
  const Vec2 a(1e-8, -2e-8);
  Mat2 G;
  G << 1e-3, -2e-3, 0.5e-3, -1e-3;
  GrainState s = makeGrainState(pc, quartz());
  s.u = pc.patchValuesOf([&](const Vec2& X) -> Vec2 { return a + G * X; });
  const std::vector<Vec2> x = deformedBoundary(pc, grain, s);
  ASSERT_EQ(x.size(), grain.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec2 X = grain.vertex(i);
    EXPECT_LE((x[i] - (X + a + G * X)).norm(), 1e-12 * kR);
  }
}

TEST(ContactTransfer, ForcesOnTheTwoGrainsBalance) {
  const ConvexPolygon a = square(0, 0, 2 * kR), b = square(1.9 * kR, 0.7 * kR, 2 * kR);
  const PhysicalCover pa(coverFor(a, 0.45 * kR), a), pb(coverFor(b, 0.45 * kR), b);
  const DeformedBoundary ba(pa, a), bb(pb, b);
  VertexEdgeGeom g;  // vertex 0 of b on edge 1 of a (the right edge), at t = 0.35
  g.vertexBody = 1;
  g.vertexIndex = 0;
  g.edgeBody = 0;
  g.edgeIndex = 1;
  g.t = 0.35;
  ContactForce cf;
  cf.state = ContactState::Locked;
  cf.forceOnVertexBody = Vec2(3.0, -0.4);
  cf.forceOnEdgeBody = -cf.forceOnVertexBody;
  Eigen::VectorXd fa = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pa.dofCount()));
  Eigen::VectorXd fb = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pb.dofCount()));
  addContactForce(g, cf, bb, ba, fb, fa);
  const Vec2 sa = resultant(fa), sb = resultant(fb);
  EXPECT_LE((sa - cf.forceOnEdgeBody).norm(), 1e-12 * cf.forceOnVertexBody.norm());
  EXPECT_LE((sb - cf.forceOnVertexBody).norm(), 1e-12 * cf.forceOnVertexBody.norm());
  // The edge body's moment is that of the force at the edge point of parameter t.
  Real moment = 0;
  for (std::size_t k = 0; k < pa.patches().size(); ++k)
    moment += cross(pa.patches()[k].position, Vec2(fa[static_cast<Eigen::Index>(2 * k)],
                                                   fa[static_cast<Eigen::Index>(2 * k + 1)]));
  const Vec2 edgePoint = (1 - g.t) * a.vertex(1) + g.t * a.vertex(2);
  EXPECT_LE(std::abs(moment - cross(edgePoint, cf.forceOnEdgeBody)),
            1e-12 * edgePoint.norm() * cf.forceOnVertexBody.norm());
}

}  // namespace
}  // namespace capnmm
