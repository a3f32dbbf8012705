// SPDX-License-Identifier: MIT
// NmmIntegrator.hpp: NmmIntegrator, the last engine of a step: gravity, applied loads, and the
// explicit central-difference update of every deformable grain (CoverIntegrator: lumped mass,
// corotational elements, damping) and rigid body; then the new boundaries, the unbalanced force
// and, with scene.trackEnergy, the energies. 2D, per unit thickness, SI.
//
// Leapfrog in YADE's order: the forces f(n) of this step are complete when it runs; it closes
// the previous step (v(n) = v(n-1/2) + dt/2 f(n)/m, the synchronous velocity the energies use),
// then v(n+1/2) = v(n) + dt/2 f(n)/m and x(n+1) = x(n) + dt v(n+1/2). Blocked rigid DOFs keep
// their velocity (prescribed motion); fixed grains do not move. With fire.enabled, FIRE steers
// or stops the velocities v(n) of all free DOFs between the two half kicks
// (fire_relaxation.hpp), for quasi-static loading.
#pragma once

#include <memory>
#include <vector>

#include "integrator/cover_integrator.hpp"
#include "integrator/fire_relaxation.hpp"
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
  /// FIRE relaxation of all free DOFs (off by default).
  FireParameters fire;
  /// FIRE's state (alpha, steps since the last stop, stops), kept by checkpoints.
  FireState fireState;

 private:
  /// One body's share of the step's sums: |net force| over its free carriers and their count;
  /// energies (added up in body order, so the totals do not depend on the threads); FIRE's
  /// sums; the damping work of a rigid body's closing half kick [J/m].
  struct Tally {
    Real netForceSum = 0;
    std::size_t carriers = 0;
    Real kinetic = 0, elastic = 0, gravity = 0, damping = 0, boundaryWork = 0;
    FireSums fire;
    Real closingWork = 0;
  };
  // A step in two passes over the bodies, FIRE's decision between them: closing the previous
  // step (f(n), v(n)) and opening the next (half kick with f(n), new positions).
  void closeGrainStep(const Scene& scene, Body& body, std::size_t slot, Tally& tally) const;
  void openGrainStep(Body& body, std::size_t slot, const FireMix* mix) const;
  void closeRigidStep(const Scene& scene, Body& body, Real dt, Tally& tally) const;
  void openRigidStep(const Scene& scene, Body& body, Real dt, const FireMix* mix,
                     Tally& tally) const;

  struct Slot {
    const Body* body = nullptr;
    std::unique_ptr<CoverIntegrator> integrator;
  };
  std::vector<Slot> slots_;  // by body id
  Real slotsDt_ = 0;         // the step and damping the slots were built with
  DampingParameters slotsDamping_;
  std::vector<Tally> tallies_;  // by body id, this step
};

}  // namespace capnmm
