// SPDX-License-Identifier: MIT
#include "integrator/grain_state.hpp"

#include "cover/cover_assembly.hpp"

namespace capnmm {

GrainState makeGrainState(const PhysicalCover& cover, const ElasticMaterial& material) {
  GrainState s;
  const auto n = static_cast<Eigen::Index>(cover.dofCount());
  s.u = Eigen::VectorXd::Zero(n);
  s.v = Eigen::VectorXd::Zero(n);
  s.mass = assembleLumpedMass(cover, material);
  s.externalForce = Eigen::VectorXd::Zero(n);
  s.force = Eigen::VectorXd::Zero(n);
  return s;
}

Real kineticEnergy(const GrainState& s) {
  return 0.5 * (s.mass.array() * s.v.array().square()).sum();
}

Vec2 linearMomentum(const GrainState& s) {
  Vec2 p(0, 0);
  for (Eigen::Index i = 0; i + 1 < s.v.size(); i += 2)
    p += Vec2(s.mass[i] * s.v[i], s.mass[i + 1] * s.v[i + 1]);
  return p;
}

}  // namespace capnmm
