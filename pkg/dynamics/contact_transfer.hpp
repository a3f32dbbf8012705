// SPDX-License-Identifier: MIT
// contact_transfer.hpp: the force of one vertex-edge contact transferred to the patch DOFs of
// the two deformable grains through their partition-of-unity weights. 2D, per unit thickness, SI.
#pragma once

#include <Eigen/Core>

#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"
#include "contact/vertex_edge_geom.hpp"
#include "dynamics/deformed_boundary.hpp"

namespace capnmm {

/// Adds the contact force to the external force vectors of both grains.
///  - vertex body: forceOnVertexBody at the material point of the contact vertex (reference
///    vertex X_v): f_k += w_k(X_v) F;
///  - edge body: forceOnEdgeBody at the edge point of the unclamped parameter
///    t = tangentialPosition / edgeLength, split along the deformed (straight) edge onto its end
///    vertices, (1 - t) at X_a and t at X_b, each through its weights.
/// With x_i = X_i + u(X_i) and w = n . (x_v - x_a) this is exactly the gradient of the penalty
/// energy 1/2 kn w^2 with respect to the patch DOFs, so the frictionless contact is
/// conservative; sum_k f_k = F on each side exactly, so momentum is conserved. Open contacts
/// add nothing.
void addContactForce(const VertexEdgeGeom& geom, const ContactForce& force,
                     const DeformedBoundary& vertexBody, const DeformedBoundary& edgeBody,
                     Eigen::VectorXd& vertexForce, Eigen::VectorXd& edgeForce);

/// Penalty energy 1/2 kn w^2 of a closed contact (w < 0), else 0 [J/m].
Real contactSpringEnergy(const VertexEdgeGeom& geom, const ContactPhys& phys);

}  // namespace capnmm
