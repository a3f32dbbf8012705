// SPDX-License-Identifier: MIT
// InteractionLoop.hpp: InteractionLoop, geometry -> physics -> law over the collider's pairs
// (YADE's InteractionLoop with one functor of each kind), and the contact forces applied to the
// bodies: patch DOFs of grains through their weights, force and torque of rigid bodies.
#pragma once

#include <memory>
#include <vector>

#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "contact/Ip2_GrainMat_GrainMat_ContactPhys.hpp"
#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "scene/Law2_VertexEdgeGeom_ContactPhys_PendularCapillary.hpp"
#include "scene/engine.hpp"

namespace capnmm {

class Body;

/// InteractionLoop: for each potential pair with at least one movable body, Ig2 gives the
/// vertex-edge contacts of the current boundaries, Ip2 their stiffness and strength from the two
/// GrainMats, Law2 their forces (with shear history); the forces go to both bodies. With
/// pendularLaw set, that law also adds a liquid bridge per pair. With scene.trackEnergy it sets
/// energy.contact and energy.friction.
class InteractionLoop : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "InteractionLoop"; }
  /// kn of the stiffest material present with itself (the harmonic mean of two moduli never
  /// exceeds the larger one) [Pa].
  Real contactStiffnessBound(const Scene& scene) const override;
  /// geom.reach, or the pendular law's reach if that is larger.
  Real detectionReach() const override;

  Ig2_Polygon_Polygon_VertexEdgeGeom geom;
  Ip2_GrainMat_GrainMat_ContactPhys phys;
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty law;
  /// When set, the Law2 in place of `law`: its `penalty` takes the contacts and it adds the
  /// pendular bridges of the pairs with a movable body.
  std::shared_ptr<Law2_VertexEdgeGeom_ContactPhys_PendularCapillary> pendularLaw;
  /// The penalty law in use: pendularLaw->penalty when set, else law.
  Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty& penaltyLaw() {
    return pendularLaw ? pendularLaw->penalty : law;
  }
  const Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty& penaltyLaw() const {
    return pendularLaw ? pendularLaw->penalty : law;
  }

 private:
  // Each pair's contacts, found on several threads, then joined in pair order.
  std::vector<std::vector<VertexEdgeGeom>> pairGeoms_;
};

/// Adds one contact's forces to its two bodies (open contacts add nothing). Vertex side at the
/// contact vertex, edge side at the unclamped foot split onto the edge's ends, as
/// addContactForce; a rigid body takes the force at that point and its moment about the
/// centroid.
void applyContactForce(const VertexEdgeGeom& geom, const ContactForce& force, Body& vertexBody,
                       Body& edgeBody);

}  // namespace capnmm
