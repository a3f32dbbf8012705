// SPDX-License-Identifier: MIT
// critical_time_step.hpp: the stable time step of the explicit central-difference integrator for
// one grain, from an upper bound of its highest natural frequency. 2D, per unit thickness, SI.
#pragma once

#include <Eigen/Core>

#include "cover/elastic_material.hpp"
#include "cover/physical_cover.hpp"

namespace capnmm {

/// Gershgorin row sums sum_j |K_ij| of the grain's stiffness, accumulated element by element
/// (sum_e |K_e| rows, an upper bound of the |K| rows), per DOF [N/m per m].
Eigen::VectorXd stiffnessRowSums(const PhysicalCover& cover, const ElasticMaterial& material);

/// Bound omega_hat >= omega_max of K phi = omega^2 M phi (lumped M) by Gershgorin's theorem on
/// M^-1 K: omega_hat^2 = max_i sum_j |K_ij| / m_i, with the row sums accumulated element by
/// element (sum_e |K_e| rows, an upper bound of |K| rows) [rad/s]. Exact for a uniform 1D bar;
/// unlike an altitude / wave-speed rule it also covers patches whose mass is small because the
/// grain meets only the outer rim of their star (small weights w_k, full gradients g_k). A
/// contact spring k between DOFs adds k to each of their rows.
Real maxFrequencyBound(const PhysicalCover& cover, const ElasticMaterial& material);

/// Central-difference stability limit 2 / omega_hat (<= 2 / omega_max) [s]; use it times a safety
/// factor < 1 (e.g. 0.9).
Real criticalTimeStep(const PhysicalCover& cover, const ElasticMaterial& material);

/// P-wave speed c_p = sqrt(D_00 / rho): plane strain sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho)),
/// plane stress sqrt(E / ((1 - nu^2) rho)) [m/s].
Real pWaveSpeed(const ElasticMaterial& material);

/// The classical element rule min over the elements' mesh triangles of (smallest altitude) / c_p
/// [s]; for comparison only (it ignores the small-weight patches, see maxFrequencyBound).
Real altitudeTimeStep(const PhysicalCover& cover, const ElasticMaterial& material);

}  // namespace capnmm
