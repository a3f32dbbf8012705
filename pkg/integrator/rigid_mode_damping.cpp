// SPDX-License-Identifier: MIT
#include "integrator/rigid_mode_damping.hpp"

#include <Eigen/LU>

#include "integrator/damping.hpp"

namespace capnmm {
namespace {

using Mode = Eigen::Vector3d;

Real sign(Real x) { return (x > 0) - (x < 0); }

}  // namespace

// With r = x_p - c, an x DOF's mode vector is b = (1, 0, -r_y) and a y DOF's b = (0, 1, r_x),
// written out below: b . w is w_0 - r_y w_2 (x) or w_1 + r_x w_2 (y).
void rigidModeDampedForce(const Eigen::VectorXd& force, const Eigen::VectorXd& velocity,
                          const Eigen::VectorXd& mass, const Eigen::VectorXd& positions, Real alpha,
                          Eigen::VectorXd& damped) {
  const Eigen::Index n = force.size();
  damped = force;
  if (alpha <= 0) return;
  Vec2 centre{0, 0};
  Real total = 0;
  int carriers = 0;
  for (Eigen::Index i = 0; i < n; i += 2) {
    const Real m = mass[i] + mass[i + 1];
    if (m > 0) centre += m * Vec2(positions[i], positions[i + 1]), total += m, ++carriers;
  }
  if (carriers < 2) {
    for (Eigen::Index j = 0; j < n; ++j)
      damped[j] = cundallDampedForce(force[j], velocity[j], alpha);
    return;
  }
  centre /= total;
  // Mode mass matrix G, momentum sum m_j v_j b_j and generalised force Q = sum f_j b_j (DOFs
  // with mass only).
  Eigen::Matrix3d modeMass = Eigen::Matrix3d::Zero();
  Mode momentum = Mode::Zero(), generalisedForce = Mode::Zero();
  for (Eigen::Index i = 0; i < n; i += 2) {
    const Real rx = positions[i] - centre.x(), ry = positions[i + 1] - centre.y();
    const Real mx = mass[i], my = mass[i + 1];
    if (mx > 0) {
      modeMass(0, 0) += mx, modeMass(0, 2) -= mx * ry, modeMass(2, 2) += mx * ry * ry;
      momentum[0] += mx * velocity[i], momentum[2] -= mx * velocity[i] * ry;
      generalisedForce[0] += force[i], generalisedForce[2] -= force[i] * ry;
    }
    if (my > 0) {
      modeMass(1, 1) += my, modeMass(1, 2) += my * rx, modeMass(2, 2) += my * rx * rx;
      momentum[1] += my * velocity[i + 1], momentum[2] += my * velocity[i + 1] * rx;
      generalisedForce[1] += force[i + 1], generalisedForce[2] += force[i + 1] * rx;
    }
  }
  modeMass(2, 0) = modeMass(0, 2), modeMass(2, 1) = modeMass(1, 2);
  const Eigen::Matrix3d inverse = modeMass.inverse();
  const Mode q = inverse * momentum, accel = inverse * generalisedForce;
  Mode dampedModes;
  for (int k = 0; k < 3; ++k) dampedModes[k] = -alpha * std::abs(generalisedForce[k]) * sign(q[k]);
  // Deformation damping per DOF (added to `damped`), and the sum of its mode components.
  Mode deformationModes = Mode::Zero();
  for (Eigen::Index i = 0; i < n; i += 2) {
    const Real rx = positions[i] - centre.x(), ry = positions[i + 1] - centre.y();
    if (mass[i] > 0) {
      const Real fd = force[i] - mass[i] * (accel[0] - ry * accel[2]);
      const Real d = -alpha * std::abs(fd) * sign(velocity[i] - (q[0] - ry * q[2]));
      damped[i] += d, deformationModes[0] += d, deformationModes[2] -= d * ry;
    }
    if (mass[i + 1] > 0) {
      const Real fd = force[i + 1] - mass[i + 1] * (accel[1] + rx * accel[2]);
      const Real d = -alpha * std::abs(fd) * sign(velocity[i + 1] - (q[1] + rx * q[2]));
      damped[i + 1] += d, deformationModes[1] += d, deformationModes[2] += d * rx;
    }
  }
  // The rigid damping, minus the rigid part of the deformation damping: m_j b_j . G^-1 (...).
  const Mode modes = inverse * (dampedModes - deformationModes);
  for (Eigen::Index i = 0; i < n; i += 2) {
    const Real rx = positions[i] - centre.x(), ry = positions[i + 1] - centre.y();
    if (mass[i] > 0) damped[i] += mass[i] * (modes[0] - ry * modes[2]);
    if (mass[i + 1] > 0) damped[i + 1] += mass[i + 1] * (modes[1] + rx * modes[2]);
  }
}

}  // namespace capnmm
