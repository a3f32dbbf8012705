// SPDX-License-Identifier: MIT
// rigid_mode_damping.hpp: Cundall local damping of one deformable grain with its rigid-body
// modes (two translations, one rotation) damped as a whole and its deformation DOF by DOF, so
// that vibrating patches exert no net damping force or torque on the grain. 2D, SI.
//
// Per-DOF Cundall damping f_j (1 - alpha sign(f_j v_j)) of a grain that drifts while its patches
// vibrate adds up to a net force alpha sum |f_j| against the drift: in a creeping packing the
// damping carries load and the grains never come to rest. Split instead: with b_j the rigid
// mode vector of DOF j (an x DOF at r = x_p - c: (1, 0, -r_y); a y DOF: (0, 1, r_x)), the mass
// matrix of the modes G = sum m_j b_j b_j^T, the rigid velocity q = G^-1 sum m_j v_j b_j and the
// generalised force Q = sum f_j b_j, each DOF's force is its rigid share m_j b_j . G^-1 Q plus
// its deformation force f^d_j, and its velocity b_j . q plus v^d_j. The damped force is
//   f~_j = f_j - alpha m_j b_j . G^-1 (|Q| o sign q) + P(-alpha |f^d| o sign v^d)_j,
// P(d)_j = d_j - m_j b_j . G^-1 sum_i b_i d_i removing the rigid part of the deformation term.
// Both terms do work <= 0: -alpha sum_k |Q_k| |q_k| and -alpha sum_j |f^d_j| |v^d_j| (the
// projection is mass-orthogonal to v^d). A rigid body moving as one is damped as YADE damps it.
#pragma once

#include <Eigen/Core>

#include "core/math.hpp"

namespace capnmm {

/// Damped forces f~ (DOF order x0, y0, x1, ...) of one grain with Cundall's `alpha` in [0, 1),
/// written to `damped` (resized): `force` the undamped net forces [N/m], `velocity` [m/s],
/// `mass` the inertia per DOF [kg/m] (DOFs of mass 0 keep their force and take no part in the
/// modes), `positions` the patches' current positions in the same order (x0, y0, x1, ...) [m].
/// Falls back to per-DOF damping if the modes are degenerate (fewer than two patches with mass).
void rigidModeDampedForce(const Eigen::VectorXd& force, const Eigen::VectorXd& velocity,
                          const Eigen::VectorXd& mass, const Eigen::VectorXd& positions, Real alpha,
                          Eigen::VectorXd& damped);

}  // namespace capnmm
