// SPDX-License-Identifier: MIT
// integrator_fixtures.hpp: grains, fields and helpers shared by the integrator tests (SI units;
// grains of the paper's size, R = 0.01 mm, quartz-like material).
#pragma once

#include <functional>

#include "cover/cover_fixtures.hpp"
#include "integrator/corotational_forces.hpp"
#include "integrator/cover_integrator.hpp"
#include "integrator/critical_time_step.hpp"

namespace capnmm::integrator_test {

using namespace cover_test;

/// A free square grain of side 2R with about 60 manifold elements, and its cover.
struct SquareGrain {
  ConvexPolygon grain = square(0.13 * kR, -0.21 * kR, 2 * kR);
  Vec2 centre = Vec2(1.13 * kR, 0.79 * kR);  ///< the square's centre [m]
  PhysicalCover cover = PhysicalCover(coverFor(grain, 0.45 * kR), grain);
  ElasticMaterial material = quartz();
};

/// Rotation matrix by angle [rad].
inline Mat2 rotation(Real angle) {
  Mat2 R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

/// Patch values of the linear field x -> a + G (x - c).
inline Eigen::VectorXd linearField(const PhysicalCover& pc, const Vec2& a, const Mat2& G,
                                   const Vec2& c) {
  return pc.patchValuesOf([&](const Vec2& x) -> Vec2 { return a + G * (x - c); });
}

/// Kinetic + elastic energy [J/m].
inline Real totalEnergy(const SquareGrain& g, const GrainState& s) {
  return kineticEnergy(s) + elasticEnergy(g.cover, g.material, s.u);
}

}  // namespace capnmm::integrator_test
