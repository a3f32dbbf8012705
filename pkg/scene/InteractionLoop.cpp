// SPDX-License-Identifier: MIT
#include "scene/InteractionLoop.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "dynamics/contact_transfer.hpp"
#include "scene/boundary_load.hpp"
#include "scene/scene.hpp"

namespace capnmm {

namespace {

// The edge point of the unclamped foot parameter and its split (1 - t, t) onto the edge ends.
Real footParameter(const VertexEdgeGeom& g) {
  return g.edgeLength > 0 ? g.tangentialPosition / g.edgeLength : g.t;
}

// True if Ip2 gives the same ContactPhys for a and b (all its inputs are equal).
bool sameMaterial(const GrainMat& a, const GrainMat& b) {
  return a.youngModulus == b.youngModulus && a.frictionAngle == b.frictionAngle &&
         a.cohesion == b.cohesion;
}

}  // namespace

void applyContactForce(const VertexEdgeGeom& g, const ContactForce& f, Body& vb, Body& eb) {
  if (f.state == ContactState::Open) return;
  applyBoundaryLoad({vb.id, static_cast<std::size_t>(g.vertexIndex), 0, f.forceOnVertexBody}, vb);
  applyBoundaryLoad(
      {eb.id, static_cast<std::size_t>(g.edgeIndex), footParameter(g), f.forceOnEdgeBody}, eb);
}

Real InteractionLoop::contactStiffnessBound(const Scene& scene) const {
  const GrainMat* stiffest = nullptr;
  for (const auto& b : scene.bodies())
    if (!stiffest || b->contactMaterial().youngModulus > stiffest->youngModulus)
      stiffest = &b->contactMaterial();
  return stiffest ? phys(*stiffest, *stiffest).kn : 0;
}

Real InteractionLoop::detectionReach() const {
  return pendularLaw ? std::max(geom.reach, pendularLaw->detectionReach()) : geom.reach;
}

void InteractionLoop::action(Scene& scene) {
  geom.validate();
  phys.validate();
  if (pendularLaw) pendularLaw->validate();
  InteractionContainer& ic = scene.interactions;
  // The edge normals of every body's boundary, once per step (flat, body i from first[i]).
  const auto& bodies = scene.bodies();
  std::vector<std::size_t> first(bodies.size() + 1, 0);
  for (std::size_t i = 0; i < bodies.size(); ++i)
    first[i + 1] = first[i] + bodies[i]->current().size();
  std::vector<Vec2> normals(first.back());
  for (std::size_t i = 0; i < bodies.size(); ++i)
    for (std::size_t j = 0; j < bodies[i]->current().size(); ++j)
      normals[first[i] + j] =
          Ig2_Polygon_Polygon_VertexEdgeGeom::edgeNormal(bodies[i]->current(), j);
  std::vector<std::pair<int, int>> movable;  // the pairs with a movable body
  for (const auto& [i, j] : ic.potentialPairs)
    if (!(scene.body(i).fixed() && scene.body(j).fixed())) movable.emplace_back(i, j);
  pairGeoms_.resize(movable.size());
  parallelFor(movable.size(), [&](std::size_t k) {
    const auto [i, j] = movable[k];
    pairGeoms_[k].clear();
    geom.append(scene.body(i).current(), normals.data() + first[static_cast<std::size_t>(i)], i,
                scene.body(j).current(), normals.data() + first[static_cast<std::size_t>(j)], j,
                pairGeoms_[k]);
  });
  ic.geoms.clear();
  for (std::size_t k = 0; k < movable.size(); ++k)
    ic.geoms.insert(ic.geoms.end(), pairGeoms_[k].begin(), pairGeoms_[k].end());
  ic.phys.clear();
  ic.phys.reserve(ic.geoms.size());
  // Ip2 depends only on the two materials: reuse the last result while they are the same.
  const GrainMat *lastV = nullptr, *lastE = nullptr;
  ContactPhys last;
  for (const VertexEdgeGeom& g : ic.geoms) {
    const GrainMat& mv = scene.body(g.vertexBody).contactMaterial();
    const GrainMat& me = scene.body(g.edgeBody).contactMaterial();
    if (!lastV || !sameMaterial(mv, *lastV) || !sameMaterial(me, *lastE))
      last = phys(mv, me), lastV = &mv, lastE = &me;
    ic.phys.push_back(last);
  }
  ic.forces = penaltyLaw().applyAll(ic.geoms, ic.phys);
  for (std::size_t k = 0; k < ic.geoms.size(); ++k)
    applyContactForce(ic.geoms[k], ic.forces[k], scene.body(ic.geoms[k].vertexBody),
                      scene.body(ic.geoms[k].edgeBody));
  if (pendularLaw) pendularLaw->applyBridges(scene, movable);
  if (!scene.trackEnergy) return;
  Real e = 0;
  for (std::size_t k = 0; k < ic.geoms.size(); ++k) {
    e += contactSpringEnergy(ic.geoms[k], ic.phys[k]);
    if (ic.phys[k].ks > 0 && ic.forces[k].state != ContactState::Open)
      e += 0.5 * ic.forces[k].shearForce * ic.forces[k].shearForce / ic.phys[k].ks;
  }
  scene.energy.contact = e;
  scene.energy.friction = penaltyLaw().totalSlipWork();
}

}  // namespace capnmm
