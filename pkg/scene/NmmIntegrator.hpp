// SPDX-License-Identifier: MIT
// NmmIntegrator.hpp: NmmIntegrator, the last engine of a step: gravity, applied loads, and the
// explicit central-difference update of every deformable grain (CoverIntegrator: lumped mass,
// corotational elements, damping) and rigid body; then the new boundaries, the unbalanced force
// and, with scene.trackEnergy, the energies. 2D, per unit thickness, SI.
//
// Leapfrog in YADE's order: the forces f(n) of this step are complete when it runs; it closes
// the previous step (v(n) = v(n-1/2) + dt/2 f(n)/m, the synchronous velocity the energies use),
// then v(n+1/2) = v(n) + dt/2 f(n)/m and x(n+1) = x(n) + dt v(n+1/2). Blocked rigid DOFs keep
// their velocity (prescribed motion); fixed grains do not move.
#pragma once

#include <memory>
#include <vector>

#include "integrator/cover_integrator.hpp"
#include "scene/engine.hpp"

namespace capnmm {

class Body;

/// NmmIntegrator: moves all bodies by one step.
class NmmIntegrator : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "NmmIntegrator"; }

  /// Cundall local damping (on patch DOFs, or rigid modes + deformation, and rigid DOFs) and
  /// mass-proportional viscous damping.
  DampingParameters damping;

 private:
  void integrateGrain(Scene& scene, Body& body, std::size_t slot, Real dt);
  void integrateRigid(Scene& scene, Body& body, Real dt);

  struct Slot {
    const Body* body = nullptr;
    std::unique_ptr<CoverIntegrator> integrator;
  };
  std::vector<Slot> slots_;  // by body id
  Real slotsDt_ = 0;         // the step and damping the slots were built with
  DampingParameters slotsDamping_;
  // Accumulated this step: sum |net force| over free carriers and their count; energies.
  Real netForceSum_ = 0;
  std::size_t carriers_ = 0;
  Real kinetic_ = 0, elastic_ = 0, gravity_ = 0, damping_ = 0, boundaryWork_ = 0;
};

}  // namespace capnmm
