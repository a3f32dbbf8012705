// SPDX-License-Identifier: MIT
// test_block_on_incline.cpp: a rigid unit block (translation only) on a rigid incline of angle
// beta, through the full contact pipeline (narrow phase, Ip2, Coulomb law) and an explicit
// central-difference step: with critical viscous damping on the block it holds (locked, at the
// shear-spring displacement W sin(beta) / (2 ks) within 1 %) when tan(beta) < tan(phi); undamped
// it slides with acceleration g (sin(beta) - cos(beta) tan(phi)) within 2 % otherwise.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "contact/Ip2_GrainMat_GrainMat_ContactPhys.hpp"
#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "contact_fixtures.hpp"

namespace capnmm {
namespace {

using namespace contact_test;

struct InclineRun {
  Real downslopeDisplacement = 0;  ///< final block displacement down the slope [m]
  Real maxDownslope = 0;           ///< largest one [m]
  Real acceleration = 0;           ///< mean down-slope acceleration over the last half [m/s^2]
  bool everSlid = false;
  int contacts = 0;
};

// `damped`: viscous force -c v on the block, c critical for the two shear springs.
InclineRun runIncline(Real beta, Real phi, Real duration, bool damped) {
  const Real g = 9.81, mass = 1;  // unit block of density 1 kg/m^2 per m thickness
  const GrainMat mat{1e6, phi, 0};
  const ContactPhys phys = Ip2_GrainMat_GrainMat_ContactPhys{}(mat, mat);
  const Real weight = mass * g, delta0 = weight * std::cos(beta) / (2 * phys.kn);
  const auto incline = moved(rectangle(-5, -2, 10, 2), beta, Vec2::Zero());
  const auto blockLocal = moved(rectangle(-0.5, -delta0, 1, 1), beta, Vec2::Zero());
  const Vec2 down = -unitAt(beta);
  const Real dt = 0.1 * std::sqrt(mass / (2 * phys.kn));
  const Real c = damped ? 2 * std::sqrt(2 * phys.ks * mass) : 0;
  const Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty law;
  Vec2 x = Vec2::Zero(), v = Vec2::Zero();
  InclineRun run;
  const long steps = std::lround(duration / dt);
  Real vHalf = 0;
  for (long n = 0; n < steps; ++n) {
    const auto block = moved(blockLocal, 0, x);
    const auto geoms = ig(block, 1, incline, 0);
    const auto forces = law.applyAll(geoms, phys);
    Vec2 f = Vec2(0, -weight) - c * v;
    for (std::size_t k = 0; k < forces.size(); ++k) {
      f += geoms[k].vertexBody == 1 ? forces[k].forceOnVertexBody : forces[k].forceOnEdgeBody;
      run.everSlid |= forces[k].state == ContactState::Sliding;
    }
    run.contacts = static_cast<int>(forces.size());
    v += dt * f / mass;
    x += dt * v;
    run.maxDownslope = std::max(run.maxDownslope, x.dot(down));
    if (n == steps / 2) vHalf = v.dot(down);
  }
  run.downslopeDisplacement = x.dot(down);
  run.acceleration = (v.dot(down) - vHalf) / ((steps - 1 - steps / 2) * dt);
  return run;
}

TEST(BlockOnIncline, HoldsBelowTheFrictionAngle) {
  const Real beta = 28 * kPi / 180, phi = 30 * kPi / 180;
  const InclineRun run = runIncline(beta, phi, 0.05, true);
  const Real ks = 0.5 * 10 * 1e6;  // default beta = 10, ks/kn = 0.5
  const Real uStatic = 9.81 * std::sin(beta) / (2 * ks);
  EXPECT_EQ(run.contacts, 2);
  EXPECT_FALSE(run.everSlid);
  EXPECT_NEAR(run.downslopeDisplacement, uStatic, 0.01 * uStatic);
  EXPECT_LE(run.maxDownslope, 1.05 * uStatic);
  EXPECT_LT(std::abs(run.acceleration), 1e-3);
  std::printf("block on incline (hold): u = %.6e m, W sin(beta) / (2 ks) = %.6e m\n",
              run.downslopeDisplacement, uStatic);
}

TEST(BlockOnIncline, SlidesAboveTheFrictionAngle) {
  const Real beta = 40 * kPi / 180, phi = 30 * kPi / 180;
  const InclineRun run = runIncline(beta, phi, 0.2, false);
  const Real expected = 9.81 * (std::sin(beta) - std::cos(beta) * std::tan(phi));
  EXPECT_EQ(run.contacts, 2);
  EXPECT_TRUE(run.everSlid);
  EXPECT_NEAR(run.acceleration, expected, 0.02 * expected);
  std::printf("block on incline: a = %.6f m/s^2, theory %.6f (rel. err %.2e)\n", run.acceleration,
              expected, std::abs(run.acceleration / expected - 1));
}

}  // namespace
}  // namespace capnmm
