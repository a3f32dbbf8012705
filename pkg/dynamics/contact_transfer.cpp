// SPDX-License-Identifier: MIT
#include "dynamics/contact_transfer.hpp"

namespace capnmm {

void addContactForce(const VertexEdgeGeom& geom, const ContactForce& force,
                     const DeformedBoundary& vertexBody, const DeformedBoundary& edgeBody,
                     Eigen::VectorXd& vertexForce, Eigen::VectorXd& edgeForce) {
  if (force.state == ContactState::Open) return;
  addPointForce(vertexBody.vertexWeights(static_cast<std::size_t>(geom.vertexIndex)),
                force.forceOnVertexBody, vertexForce);
  const auto a = static_cast<std::size_t>(geom.edgeIndex);
  const std::size_t b = (a + 1) % edgeBody.size();
  // The unclamped foot parameter: the gap is measured to the edge's line, so this split is its
  // exact gradient also when the foot lies just beyond an end (corner contacts).
  const Real t = geom.edgeLength > 0 ? geom.tangentialPosition / geom.edgeLength : geom.t;
  addPointForce(edgeBody.vertexWeights(a), (1 - t) * force.forceOnEdgeBody, edgeForce);
  addPointForce(edgeBody.vertexWeights(b), t * force.forceOnEdgeBody, edgeForce);
}

Real contactSpringEnergy(const VertexEdgeGeom& geom, const ContactPhys& phys) {
  return geom.gap < 0 ? 0.5 * phys.kn * geom.gap * geom.gap : 0;
}

}  // namespace capnmm
