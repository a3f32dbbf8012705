// SPDX-License-Identifier: MIT
// CapillaryEngine.hpp: CapillaryEngine, the capillary water on the current bodies and its
// forces on them: the soil-water coupling step of the engine list. 2D, per unit thickness, SI.
#pragma once

#include <optional>
#include <vector>

#include "capillary/capillary_solver.hpp"
#include "scene/boundary_load.hpp"
#include "scene/engine.hpp"

namespace capnmm {

/// CapillaryEngine: every updatePeriod steps it solves the water distribution on the current
/// (deformed, moved) boundaries at a given radius or suction, or holding a water area
/// (warm-started from the last r), and turns suction Sm on every wetted piece (a point force Sm *
/// length along the outward normal at the piece's midpoint: on a straight edge this is the
/// consistent nodal force of the uniform load) and the surface tension Ts at every contact line
/// (along the meniscus) into BoundaryLoads; every step it adds the last loads to the bodies. Put it
/// after the InteractionLoop, before the integrator. A deformed grain whose boundary has become a
/// little concave is solved on its convex hull, if no vertex lies deeper inside the hull than
/// 1e-2 of the grain's size (else the update stops with an InputError naming the body).
///
/// A Scene checkpoint holds the engine's dynamic state: the control targets (conserveWater turns
/// a radius or suction control into a water-area one), the step and count of the last solve, the
/// loads being applied and the last result (as the CLI writes it, without the wetted pieces,
/// which live on as the loads). After loadCheckpoint result() is that last solve, so the Python
/// attributes read what they read in the uninterrupted run, a volume control warm-starts from
/// its radius, and the next solve comes at the same step.
class CapillaryEngine : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "CapillaryEngine"; }

  CapillaryOptions options;  ///< surface tension, pore area, domain, tolerances
  Real radius = 0;           ///< meniscus radius r [m] > 0 for radius control, else 0
  Real suction = 0;          ///< Sm [Pa] > 0 for suction control, else 0
  Real waterArea = 0;        ///< water area to hold [m^2] > 0 for volume control, else 0
  /// First guess of r for volume control before any solve [m] (later: the last r).
  std::optional<Real> guessRadius;
  /// With radius or suction control: from the first solve on, hold its water area.
  bool conserveWater = false;
  long updatePeriod = 1;  ///< steps between water updates, >= 1 [-]
  /// While options.contactTolerance is 0: faces closer than this times the median body size
  /// touch, with no water film between them (contacts open and close by round-off-sized gaps in
  /// a coupled run); 0 turns it off [-].
  Real relativeContactTolerance = 1e-6;

  /// The last solve, if any.
  const std::optional<CapillaryResult>& result() const { return result_; }
  /// The loads applied each step (from the last solve).
  const std::vector<BoundaryLoad>& loads() const { return loads_; }
  long updates() const { return updates_; }        ///< solves so far
  long lastUpdate() const { return lastUpdate_; }  ///< scene.iter of the last solve
  /// Puts back the state of a checkpoint: the last solve (none before the first), its loads and
  /// the step and count of solves.
  void restore(std::optional<CapillaryResult> result, std::vector<BoundaryLoad> loads,
               long lastUpdate, long updates);

  /// The loads of a solve (CapillaryResult::loads) on the scene's current bodies.
  static std::vector<BoundaryLoad> loadsOf(const CapillaryResult& result, const Scene& scene);

 private:
  void validate() const;
  void update(const Scene& scene);

  std::optional<CapillaryResult> result_;
  std::vector<BoundaryLoad> loads_;
  long lastUpdate_ = 0, updates_ = 0;
};

}  // namespace capnmm
