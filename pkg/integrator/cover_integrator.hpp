// SPDX-License-Identifier: MIT
// cover_integrator.hpp: CoverIntegrator, explicit central-difference time integration of one
// deformable NMM grain with lumped mass, corotational internal forces and optional damping.
// 2D, per unit thickness (1 m), SI.
//
// One step of length dt (velocity-Verlet form of the central difference; u and v at the same
// time, so kinetic + elastic energy is a synchronous total):
//   v(n+1/2) = (1 - c dt/2) v(n) + dt/2 f~(n) / m
//   u(n+1)   = u(n) + dt v(n+1/2)
//   f(n+1)   = f_ext - f_int(u(n+1))
//   v(n+1)   = (v(n+1/2) + dt/2 f~(n+1) / m) / (1 + c dt/2)
// f~ = f (1 - alpha sign(f v)) per DOF (Cundall, with the velocity being updated; or, with
// damping.rigidModes, rigid modes and deformation damped apart: rigid_mode_damping.hpp), c the
// mass-proportional viscous damping (the force -c m v, central in time: explicit in the first
// half, implicit in the second half). The work of the damping forces is added to
// state.dampingDissipation.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "cover/elastic_material.hpp"
#include "cover/physical_cover.hpp"
#include "integrator/damping.hpp"
#include "integrator/grain_state.hpp"

namespace capnmm {

/// CoverIntegrator: advances a GrainState of one grain by fixed explicit steps.
class CoverIntegrator {
 public:
  /// Keeps references to `cover` and `material` (they must outlive the integrator). Throws
  /// InputError naming `time_step` (dt <= 0 or not finite), `local_damping` or `viscous_damping`.
  CoverIntegrator(const PhysicalCover& cover, const ElasticMaterial& material, Real timeStep,
                  DampingParameters damping = {});

  Real timeStep() const { return dt_; }  ///< dt [s]
  const DampingParameters& damping() const { return damping_; }

  /// state.force = f_ext - f_int(state.u); sets state.forcesCurrent.
  void updateForces(GrainState& state) const;
  /// One step (updates forces first if !state.forcesCurrent); = beginStep then endStep.
  void step(GrainState& state) const;
  /// First half of a step: the first half kick with state.force, then u(n+1) = u(n) + dt
  /// v(n+1/2). Between beginStep and endStep a caller may set externalForce from u(n+1)
  /// (contact forces), keeping the scheme velocity Verlet for position-dependent loads.
  void beginStep(GrainState& state) const;
  /// Second half: f(n+1) = f_ext - f_int(u(n+1)), the second half kick, time and step count.
  void endStep(GrainState& state) const;
  /// `count` steps.
  void run(GrainState& state, std::size_t count) const;

 private:
  void halfKick(GrainState& state, bool first) const;

  /// What the internal force needs of one element, copied once out of the cover (compact).
  struct ElementData {
    std::array<Eigen::Index, 6> dofs;  ///< elementDofs
    std::array<Vec2, 3> gradients;     ///< weight gradients [1/m]
    Real area = 0;                     ///< [m^2]
  };

  const PhysicalCover& cover_;
  const ElasticMaterial& material_;
  Real dt_;
  DampingParameters damping_;
  std::vector<ElementData> elements_;
  Eigen::VectorXd referencePositions_;  ///< patch positions (x0, y0, x1, ...) [m]
  // Scratch of the rigid-mode damping (one integrator per grain), so a step allocates nothing.
  mutable Eigen::VectorXd positions_, damped_;
};

}  // namespace capnmm
