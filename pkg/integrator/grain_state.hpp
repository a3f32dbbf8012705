// SPDX-License-Identifier: MIT
// grain_state.hpp: GrainState, the dynamic state of one deformable grain on its patch DOFs
// (patch p: DOFs 2p, 2p+1). 2D, per unit thickness (1 m), SI.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "cover/elastic_material.hpp"
#include "cover/physical_cover.hpp"

namespace capnmm {

/// GrainState: displacements, velocities, lumped mass and forces of one grain's patch DOFs.
struct GrainState {
  Eigen::VectorXd u;              ///< patch displacements [m]
  Eigen::VectorXd v;              ///< patch velocities, at the same time as u [m/s]
  Eigen::VectorXd mass;           ///< lumped mass per DOF (cover_assembly) [kg/m]
  Eigen::VectorXd externalForce;  ///< applied nodal forces, constant until changed [N/m]
  Eigen::VectorXd force;          ///< net undamped force f_ext - f_int(u) [N/m]
  bool forcesCurrent = false;     ///< false after editing u or externalForce: recompute `force`
  Real time = 0;                  ///< simulated time [s]
  Real dampingDissipation = 0;    ///< energy removed by the damping forces, >= 0 [J/m]
  std::size_t steps = 0;          ///< steps taken [-]
  bool midStep = false;           ///< between beginStep and endStep: v is v(n+1/2)

  Eigen::Index dofCount() const { return u.size(); }
};

/// A grain at rest, undeformed, with the lumped mass of `material` and no external force.
GrainState makeGrainState(const PhysicalCover& cover, const ElasticMaterial& material);

/// Kinetic energy 1/2 sum_i m_i v_i^2 [J/m].
Real kineticEnergy(const GrainState& s);

/// Total linear momentum sum_p m_p v_p [kg m/s per m].
Vec2 linearMomentum(const GrainState& s);

}  // namespace capnmm
