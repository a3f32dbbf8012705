// SPDX-License-Identifier: MIT
// capillary_types.hpp: inputs and results of the capillary water solver (SI units, per unit
// thickness).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// A convex body as the capillary solver sees it: grain or wall, with its contact angle.
struct CapillaryBody {
  ConvexPolygon shape;
  Real contactAngle = 0;  ///< contact angle theta [rad], in [0, pi]; pi = never wetted
  bool wall = false;      ///< walls are excluded from chi and from the grain perimeter
};

/// A polygonal ring (closed, last vertex not repeated) [m].
using Ring = std::vector<Vec2>;

/// A water region: outer ring (anticlockwise) and holes (clockwise).
struct WaterPolygon {
  Ring outer;
  std::vector<Ring> holes;
};

/// One meniscus left after fusion: a circular arc of the common radius between two bodies.
struct MeniscusResult {
  Vec2 centre{0, 0};  ///< arc centre [m] (on the air side)
  Vec2 point1{0, 0};  ///< contact point on body1 [m]
  Vec2 point2{0, 0};  ///< contact point on body2 [m]
  int body1 = -1, body2 = -1;
  Real sweep = 0;  ///< arc angle from point1 to point2, clockwise about the centre [rad]
};

/// Per-body capillary results.
struct BodyCapillaryResult {
  Real wettedLength = 0;    ///< wetted boundary length [m]
  Real perimeter = 0;       ///< boundary length [m]
  Vec2 forceSuction{0, 0};  ///< suction Sm on wetted segments along their outward normal [N/m]
  Vec2 forceTension{0, 0};  ///< surface tension Ts at contact lines, along the meniscus [N/m]
  Vec2 force{0, 0};         ///< forceSuction + forceTension [N/m]
  Real torque = 0;          ///< about the body centroid, anticlockwise positive [N m/m]
  int nContactLines = 0;    ///< contact lines (meniscus ends) on this body
};

/// One capillary force on a body, where it acts: the suction on a straight wetted piece (its
/// resultant, at the piece's middle) or the tension at a contact line. A body's loads sum to its
/// force and torque.
struct CapillaryLoad {
  int body = -1;
  Vec2 point{0, 0};  ///< where the force acts [m]
  Vec2 force{0, 0};  ///< [N/m]
};

/// How well the water's forces obey Newton's third law (doc/theory.md §6).
struct ForceBalance {
  Vec2 netForce{0, 0};      ///< sum of the capillary forces on all bodies [N/m]
  Real netTorque = 0;       ///< sum of their torques about the centre of the bodies' box [N m/m]
  Real relativeForce = 0;   ///< |netForce| / largest body force [-]
  Real relativeTorque = 0;  ///< |netTorque| / (largest body force x median body size) [-]
  /// Pieces of free water boundary that are not one meniscus of radius r (left by the stages of
  /// doc/theory.md §5), closed by forces at their two contact lines.
  int closedChains = 0;
  /// Largest change those closing forces made to the tension at a contact line, / largest body
  /// force [-] (0 when every free boundary piece is a meniscus).
  Real closureForce = 0;
};

/// What a capillary solve returns.
struct CapillaryResult {
  Real radius = 0;               ///< meniscus radius r [m]
  Real suction = 0;              ///< matric suction Sm = Ts / r [Pa]
  Real waterArea = 0;            ///< water area (inside the domain, if one is given) [m^2]
  std::optional<Real> poreArea;  ///< pore area used for Sr [m^2], if known
  /// Degree of saturation Sr = water in the pore space / poreArea [-]. The pore space is the
  /// domain, else the void that bodies enclose (a box); water outside it (around a free
  /// cluster) counts in waterArea but not in Sr.
  std::optional<Real> saturation;
  int nMenisci = 0;    ///< menisci left after fusion
  Real chi = 0;        ///< sum wetted length / sum perimeter over grains [-]
  int iterations = 0;  ///< water-area evaluations of the root finder (0: fixed r)
  /// false when the target lies in a jump of area(r): the bridge that would need more water than
  /// there is (forming across a gap, or stretched past rupture) is left out, and waterArea is
  /// below the target.
  bool areaMatched = true;
  std::vector<BodyCapillaryResult> bodies;
  std::vector<CapillaryLoad> loads;  ///< every force of the water, where it acts
  std::vector<MeniscusResult> menisci;
  std::vector<WaterPolygon> water;  ///< the water distribution
  ForceBalance balance;             ///< net force and torque of the water on all bodies
};

}  // namespace capnmm
