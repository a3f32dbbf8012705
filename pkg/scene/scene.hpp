// SPDX-License-Identifier: MIT
// scene.hpp: Scene (YADE's Omega, O): bodies, engines, interactions, clock, time step, energies
// and the unbalanced force of a 2D NMM simulation. Per unit thickness, SI.
//
// One step runs the engines in order; the usual list is
//   ForceResetter, AabbCollider, InteractionLoop(Ig2, Ip2, Law2), NmmIntegrator
// (see doc/scene.md). time and iter advance after the last engine.
#pragma once

#include <memory>
#include <vector>

#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "scene/body.hpp"
#include "scene/engine.hpp"

namespace capnmm {

/// InteractionContainer: this step's candidate pairs and contacts with their physics and forces.
struct InteractionContainer {
  std::vector<std::pair<int, int>> potentialPairs;  ///< from the collider, i < j
  std::vector<VertexEdgeGeom> geoms;                ///< vertex-edge contacts within reach
  std::vector<ContactPhys> phys;                    ///< one per geom
  std::vector<ContactForce> forces;                 ///< one per geom
};

/// EnergyTracker: the energy terms of the scene [J/m]; the balance
/// kinetic + elastic + contact + gravity + damping + friction - boundaryWork stays constant.
struct EnergyTracker {
  Real kinetic = 0;       ///< 1/2 m v^2 of patches and rigid bodies (inertia mass)
  Real elastic = 0;       ///< strain energy of the grains
  Real contact = 0;       ///< 1/2 kn w^2 + Fs^2 / (2 ks) of the closed contacts
  Real gravity = 0;       ///< potential -m g . (x - x0), true masses
  Real damping = 0;       ///< dissipated by local and viscous damping (>= 0)
  Real friction = 0;      ///< dissipated by contact sliding (>= 0)
  Real boundaryWork = 0;  ///< work done on the grains by velocity-driven (blocked) rigid bodies
  /// The conserved sum.
  Real total() const {
    return kinetic + elastic + contact + gravity + damping + friction - boundaryWork;
  }
};

/// Scene: owns bodies and engines and runs the steps.
class Scene {
 public:
  /// Adds a body and returns its id (its index); throws InputError if it is already here.
  int addBody(std::shared_ptr<Body> body);
  const std::vector<std::shared_ptr<Body>>& bodies() const { return bodies_; }
  Body& body(int id);
  const Body& body(int id) const;
  /// Removes every body, interaction and engine and returns every setting (gravity, clock, dt,
  /// energies) to its default.
  void clear();

  std::vector<std::shared_ptr<Engine>> engines;  ///< run in order each step

  /// The time step [s]: the one set, else timeStepSafety * criticalTimeStep() (computed when
  /// bodies are added and at the start of every run()); 0 when nothing can move and no dt was set.
  Real timeStep() const;
  /// Fixes dt [s] (0 returns to the automatic step). Throws InputError naming `dt` when dt is
  /// negative, not finite, or above criticalTimeStep() (with the bodies and engines now present).
  void setTimeStep(Real dt);
  /// True when dt was set by setTimeStep.
  bool timeStepFixed() const { return fixedDt_ > 0; }
  /// Stability bound of the explicit step for the present bodies and contact engines
  /// (scene_time_step.hpp) [s]; +inf with nothing that moves.
  Real criticalTimeStep() const;
  /// Density scaling for quasi-static runs: raises each body's inertia (massScale >= 1, weight
  /// unchanged) so that timeStepSafety * criticalTimeStep() >= dt, then fixes the step to dt.
  void scaleDensityForTimeStep(Real dt);

  /// Runs `count` steps; checks the step against the critical bound first.
  void run(long count);
  void step();

  Real time = 0;              ///< simulated time [s]
  long iter = 0;              ///< steps done
  Vec2 gravity{0, 0};         ///< gravitational acceleration [m/s^2]
  Real timeStepSafety = 0.5;  ///< automatic dt = safety * critical [-]
  /// Contact springs that may load one boundary point at once (see coupledTimeStep) [-].
  Real springsPerPoint = 2;
  bool trackEnergy = false;  ///< NmmIntegrator fills `energy` when true (costs one element pass)
  /// step() adds each engine's action() wall time to Engine::execTime / execCount when true
  /// (YADE's O.timingEnabled; two clock reads per engine and step).
  bool timingEnabled = false;
  EnergyTracker energy;
  InteractionContainer interactions;
  /// Mean |net force| of the free patches and rigid bodies over the mean |contact force| (YADE's
  /// unbalancedForce), set by NmmIntegrator; 0 without contacts [-].
  Real unbalancedForce = 0;

 private:
  void checkTimeStep(Real dt) const;

  std::vector<std::shared_ptr<Body>> bodies_;
  Real fixedDt_ = 0;
  mutable Real automaticDt_ = 0;  // cached safety * critical; 0 = recompute
};

}  // namespace capnmm
