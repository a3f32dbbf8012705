// SPDX-License-Identifier: MIT
// capillary_solver.hpp: the capillary water solver on convex polygon bodies, suction- or
// volume-controlled. Every meniscus is a circular arc of one radius r; Sm = Ts / r.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "capillary/capillary_types.hpp"

namespace capnmm {

class WaterModel;

/// Options shared by every solve.
struct CapillaryOptions {
  Real surfaceTension = 0.07275;  ///< Ts [N/m]
  /// Pore area for Sr [m^2]; default: the void area in the domain, or else the void that the
  /// bodies enclose. Without a domain, a result with more water than this is an InputError.
  std::optional<Real> poreArea;
  std::optional<Ring> domain;     ///< if given, water and pore area are counted inside it
  Real maxOverlap = 0.05;         ///< allowed overlap area / smaller body area [-]
  Real arcAngleStep = 0.02;       ///< largest angle per chord when arcs become polygons [rad]
  /// Volume control: tolerance on ln r where area(r) jumps across the target (a pore filling);
  /// elsewhere the solve stops when the area matches to 1e-7 [-].
  Real rootTolerance = 1e-7;
  /// Bodies closer than this touch (their faces hold no film of water between them) [m]; 0:
  /// only overlapping boundaries touch. For coupled runs, where contacts open and close by
  /// round-off-sized gaps, a hair above the penalty overlaps (e.g. 1e-6 of the grain size).
  Real contactTolerance = 0;
};

/// Capillary water distribution and forces for a fixed set of bodies. The solve runs in a frame
/// moved to the bodies (their box's middle, on a power-of-two grid of the box's size), and its
/// results are moved back: where the scene is changes nothing but the round-off of its input.
class CapillarySolver {
 public:
  /// Validates options and bodies (contact angles, overlaps); throws InputError naming the field.
  CapillarySolver(std::vector<CapillaryBody> bodies, CapillaryOptions options);

  /// Water distribution at meniscus radius r [m].
  CapillaryResult solveRadius(Real radius) const;
  /// Water distribution at matric suction Sm [Pa] (r = Ts / Sm).
  CapillaryResult solveSuction(Real suction) const;
  /// Water distribution holding `waterArea` [m^2]; finds r by a bracketed Brent search,
  /// warm-started from `guessRadius` when given.
  CapillaryResult solveWaterArea(Real waterArea, std::optional<Real> guessRadius = {}) const;

  /// Water area at radius r [m^2] (the function the volume-controlled solve inverts).
  Real waterAreaAt(Real radius) const;

  const std::vector<CapillaryBody>& bodies() const { return bodies_; }
  const CapillaryOptions& options() const { return options_; }
  /// Pore area used for the degree of saturation, if it is known [m^2].
  std::optional<Real> poreArea() const;

 private:
  /// The result of the local frame, moved back to the user's.
  CapillaryResult placed(CapillaryResult local) const;

  std::vector<CapillaryBody> bodies_;
  CapillaryOptions options_;
  Vec2 origin_{0, 0};                 ///< the local frame's origin in the user's [m]
  std::vector<CapillaryBody> local_;  ///< the bodies in the local frame
  std::shared_ptr<const WaterModel> model_;
};

}  // namespace capnmm
