// SPDX-License-Identifier: MIT
// Law2_VertexEdgeGeom_ContactPhys_PendularCapillary.hpp: the Coulomb penalty law plus one
// closed-form pendular liquid bridge per body pair at a given suction (the classic pairwise
// DEM capillary law, no fusion of bridges); 2D, per unit thickness, SI.
#pragma once

#include <set>
#include <utility>
#include <vector>

#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "contact/pendular_bridge.hpp"

namespace capnmm {

class Body;
class Scene;

/// One liquid bridge of one step.
struct PendularBridge {
  int body1 = 0, body2 = 0;  ///< the pair, body1 < body2
  Real gap = 0;              ///< separation of the two current boundaries (< 0: overlap) [m]
  Real radius1 = 0;          ///< equivalent disk radius sqrt(area / pi) of body1 [m]
  Real radius2 = 0;          ///< same for body2 [m]
  Real force = 0;            ///< attraction along the line of centroids [N/m]
  Real ruptureGap = 0;       ///< the gap where this bridge breaks at this suction [m]
  Real filling1 = 0;         ///< filling angle psi on body1 [rad]
  Real filling2 = 0;         ///< filling angle psi on body2 [rad]
  Vec2 normal{1, 0};         ///< unit vector from body1's centroid to body2's [-]
  Vec2 point1{0, 0};         ///< where the line of centroids leaves body1 (its load point) [m]
  Vec2 point2{0, 0};         ///< where it leaves body2 towards body1 [m]
  Vec2 forceOnBody1{0, 0};   ///< force * normal; body2 gets the opposite [N/m]
};

/// Law2_VertexEdgeGeom_ContactPhys_PendularCapillary: the touching contacts go to `penalty`
/// (the Coulomb penalty law, unchanged); in addition every pair of non-wall bodies with contact
/// angles below 90 deg holds a bridge from the step their boundaries touch (gap <= 0, to 1e-12
/// of the radii for round-off) until the gap exceeds the closed-form rupture gap at this suction
/// (history per pair). Each body is a disk of its area-equivalent radius as curvature, at the
/// real gap of the two polygons; the force F = pendularBridge(...).force acts along the line of
/// centroids, +F on body1 and -F on body2 at the points where that line leaves them (no moment
/// about the centroids). Walls (flat, not disks) get no bridge.
class Law2_VertexEdgeGeom_ContactPhys_PendularCapillary {
 public:
  Real suction = 0;                                        ///< matric suction Sm > 0 [Pa]
  Real surfaceTension = 0.07275;                           ///< Ts > 0 [N/m]
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty penalty;  ///< the law of touching contacts

  /// Throws InputError naming `suction` or `surface_tension`.
  void validate() const;
  /// r = Ts / Sm [m].
  Real meniscusRadius() const { return surfaceTension / suction; }
  /// 2 r, above every rupture gap (which is below r (cos theta1 + cos theta2)); 0 while the
  /// inputs are invalid (the InteractionLoop's validate() then names them) [m].
  Real detectionReach() const {
    return suction > 0 && surfaceTension > 0 ? 2 * meniscusRadius() : 0;
  }

  /// The bridges of this step over `pairs` (i < j; pairs not listed lose their bridge), their
  /// forces added to the bodies through applyBoundaryLoad.
  void applyBridges(Scene& scene, const std::vector<std::pair<int, int>>& pairs);
  /// This step's bridges, in the order of the pairs.
  const std::vector<PendularBridge>& bridges() const { return bridges_; }
  /// The pairs holding a bridge (for checkpoints).
  const std::set<std::pair<int, int>>& bridgePairs() const { return pairs_; }
  /// Replaces the bridge history (restoring a checkpoint).
  void restoreBridges(const std::set<std::pair<int, int>>& pairs) { pairs_ = pairs; }

  /// Separation of two closed rings: min over the vertices of each of the signed distance to the
  /// other (the Euclidean distance for disjoint convex polygons; minus the deepest vertex
  /// penetration when they overlap) [m].
  static Real separation(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

 private:
  std::set<std::pair<int, int>> pairs_;
  std::vector<PendularBridge> bridges_;
};

}  // namespace capnmm
