// SPDX-License-Identifier: MIT
// multi_grain_stepper.hpp: DeformableGrain and MultiGrainStepper, explicit dynamics of several
// deformable NMM grains in vertex-edge penalty contact. 2D, per unit thickness, SI.
//
// One step of length dt (velocity Verlet for the contact forces as well):
//   every grain: first half kick with f(n), u(n+1) = u(n) + dt v(n+1/2)   (beginStep)
//   deformed boundaries x_i = X_i + u(X_i) -> detectContacts -> Ip2 -> Law2
//   -> f_ext(n+1) = contact forces through the weights (addContactForce)
//   every grain: f(n+1) = f_ext - f_int(u(n+1)), second half kick         (endStep)
#pragma once

#include <vector>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "contact/Ip2_GrainMat_GrainMat_ContactPhys.hpp"
#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "contact/grain_mat.hpp"
#include "cover/elastic_material.hpp"
#include "dynamics/deformed_boundary.hpp"
#include "integrator/cover_integrator.hpp"

namespace capnmm {

/// DeformableGrain: a grain's reference polygon, cover, materials, boundary map and state.
struct DeformableGrain {
  /// Cuts the cover of `reference` from `mesh`; the state starts at rest, undeformed.
  DeformableGrain(const ConvexPolygon& reference, const MathematicalCover& mesh,
                  const ElasticMaterial& material, const GrainMat& contactMaterial);

  ConvexPolygon reference;
  PhysicalCover cover;
  ElasticMaterial material;
  GrainMat contactMaterial;
  DeformedBoundary boundary;
  GrainState state;
};

/// Options of MultiGrainStepper.
struct MultiGrainOptions {
  /// dt = safety * the bound of coupledTimeStep [-]; 0.5: at 0.9 the energy error of a stiff
  /// (beta 10) collision reached 4 % (h = 0.3 R), from the contact switching on and off.
  Real safety = 0.5;
  /// Contact springs that may load the same boundary point at once: its own vertex contact and
  /// the end of the neighbour's edge in an edge-edge contact (2); more for a vertex touching
  /// several grains [-].
  Real springsPerPoint = 2;
  DampingParameters damping;
  /// Narrow phase; give it a reach > 0 (e.g. 0.05 h): with 0, corners at the same height flicker
  /// in and out of detection on round-off.
  Ig2_Polygon_Polygon_VertexEdgeGeom ig;
  Ip2_GrainMat_GrainMat_ContactPhys ip2;
};

/// The mass a point force at a material point sees, m = 1 / sum_k w_k^2 / m_k (m_k the lumped
/// patch masses; >= the smallest m_k with w_k > 0) [kg/m].
Real contactPointMass(const PointWeights& pw, const GrainState& s);

/// Stable step for grains in contact: safety * 2 / sqrt(omega_hat^2 + 2 s kn / m_min), with
/// omega_hat the largest Gershgorin bound of the grains (maxFrequencyBound), m_min the smallest
/// contactPointMass of the reference boundary vertices of all grains (every contact force enters
/// the patches through these vertices' weights), kn the largest contact stiffness of any
/// material pair and s = options.springsPerPoint. A spring kn between two points of masses
/// >= m_min has omega^2 <= 2 kn / m_min, s springs on one point at most s times that, and the
/// largest eigenvalue of M^-1 (K + K_c) is at most the sum (Weyl); the step is below both
/// 2 / omega_hat and 2 sqrt(m_min / kn) [s].
Real coupledTimeStep(const std::vector<DeformableGrain>& grains, const MultiGrainOptions& options);

/// MultiGrainStepper: owns the grains (not copyable: the integrators refer to them).
class MultiGrainStepper {
 public:
  explicit MultiGrainStepper(std::vector<DeformableGrain> grains, MultiGrainOptions options = {});
  MultiGrainStepper(const MultiGrainStepper&) = delete;
  MultiGrainStepper& operator=(const MultiGrainStepper&) = delete;

  Real timeStep() const { return dt_; }  ///< [s]
  Real time() const { return time_; }    ///< [s]
  const std::vector<DeformableGrain>& grains() const { return grains_; }
  /// Editing a state (u, v) is allowed; call refreshContacts() after editing u.
  std::vector<DeformableGrain>& grains() { return grains_; }

  /// Recomputes the contacts and the external forces from the current u (sets forcesCurrent =
  /// false on every grain).
  void refreshContacts();
  void step();
  void run(std::size_t count);

  const std::vector<VertexEdgeGeom>& contacts() const { return geoms_; }
  const std::vector<ContactForce>& contactForces() const { return forces_; }
  /// Sum of 1/2 kn w^2 over the current contacts [J/m].
  Real contactEnergy() const;

 private:
  std::vector<DeformableGrain> grains_;
  MultiGrainOptions options_;
  Real dt_ = 0, time_ = 0;
  bool contactsCurrent_ = false;
  std::vector<CoverIntegrator> integrators_;
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty law_;
  std::vector<VertexEdgeGeom> geoms_;
  std::vector<ContactPhys> phys_;
  std::vector<ContactForce> forces_;
};

}  // namespace capnmm
