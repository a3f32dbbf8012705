// SPDX-License-Identifier: MIT
#include "integrator/rigid_mode_damping.hpp"

#include <Eigen/Cholesky>

#include "integrator/damping.hpp"

namespace capnmm {
namespace {

using Mode = Eigen::Vector3d;

Real sign(Real x) { return (x > 0) - (x < 0); }

/// The rigid mode vector of DOF j (translation x, translation y, rotation about `centre`).
Mode modeOf(Eigen::Index j, const std::vector<Vec2>& positions, const Vec2& centre) {
  const Vec2 r = positions[static_cast<std::size_t>(j / 2)] - centre;
  return j % 2 == 0 ? Mode(1, 0, -r.y()) : Mode(0, 1, r.x());
}

}  // namespace

Eigen::VectorXd rigidModeDampedForce(const Eigen::VectorXd& force, const Eigen::VectorXd& velocity,
                                     const Eigen::VectorXd& mass,
                                     const std::vector<Vec2>& positions, Real alpha) {
  const Eigen::Index n = force.size();
  Eigen::VectorXd damped = force;
  if (alpha <= 0) return damped;
  Vec2 centre{0, 0};
  Real total = 0;
  int carriers = 0;
  for (Eigen::Index p = 0; 2 * p < n; ++p) {
    const Real m = mass[2 * p] + mass[2 * p + 1];
    if (m > 0) centre += m * positions[static_cast<std::size_t>(p)], total += m, ++carriers;
  }
  if (carriers < 2) {
    for (Eigen::Index j = 0; j < n; ++j)
      damped[j] = cundallDampedForce(force[j], velocity[j], alpha);
    return damped;
  }
  centre /= total;
  Eigen::Matrix3d modeMass = Eigen::Matrix3d::Zero();
  Mode momentum = Mode::Zero(), generalisedForce = Mode::Zero();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (mass[j] <= 0) continue;
    const Mode b = modeOf(j, positions, centre);
    modeMass += mass[j] * b * b.transpose();
    momentum += mass[j] * velocity[j] * b;
    generalisedForce += force[j] * b;
  }
  const Eigen::LDLT<Eigen::Matrix3d> modes(modeMass);
  const Mode q = modes.solve(momentum), accel = modes.solve(generalisedForce);
  Mode dampedModes;
  for (int k = 0; k < 3; ++k) dampedModes[k] = -alpha * std::abs(generalisedForce[k]) * sign(q[k]);
  const Mode rigidDamping = modes.solve(dampedModes);
  // Deformation damping per DOF, then its rigid part removed.
  Eigen::VectorXd deformation = Eigen::VectorXd::Zero(n);
  Mode deformationModes = Mode::Zero();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (mass[j] <= 0) continue;
    const Mode b = modeOf(j, positions, centre);
    const Real fd = force[j] - mass[j] * b.dot(accel), vd = velocity[j] - b.dot(q);
    deformation[j] = -alpha * std::abs(fd) * sign(vd);
    deformationModes += deformation[j] * b;
  }
  const Mode deformationRigid = modes.solve(deformationModes);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (mass[j] <= 0) continue;
    const Mode b = modeOf(j, positions, centre);
    damped[j] += mass[j] * b.dot(rigidDamping) + deformation[j] - mass[j] * b.dot(deformationRigid);
  }
  return damped;
}

}  // namespace capnmm
