// SPDX-License-Identifier: MIT
// scene_fixtures.hpp: small builders shared by the Scene tests (grains, walls, the usual engine
// list) in SI units.
#pragma once

#include <memory>

#include "scene/AabbCollider.hpp"
#include "scene/ForceResetter.hpp"
#include "scene/InteractionLoop.hpp"
#include "scene/NmmIntegrator.hpp"
#include "scene/scene.hpp"

namespace capnmm::testing {

/// Axis-aligned rectangle [lo, hi] [m].
inline ConvexPolygon box(Vec2 lo, Vec2 hi, const std::string& label = "box") {
  return ConvexPolygon({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, label);
}

/// Contact material with modulus E [Pa] and friction angle phi [rad].
inline GrainMat contactMat(Real E, Real phi) {
  GrainMat m;
  m.youngModulus = E;
  m.frictionAngle = phi;
  return m;
}

/// A deformable grain of elastic (E, nu, rho) and contact (E, phi) material, mesh spacing h.
inline std::shared_ptr<Body> grain(const ConvexPolygon& shape, Real E, Real nu, Real rho, Real h,
                                   Real phi) {
  return Body::deformable(shape, ElasticMaterial(E, nu, rho), contactMat(E, phi), h);
}

/// A fixed rigid wall of modulus E and friction angle phi.
inline std::shared_ptr<Body> wall(const ConvexPolygon& shape, Real E, Real phi) {
  auto b = Body::rigid(shape, 2650, contactMat(E, phi), kBlockAll);
  b->wall = true;
  return b;
}

/// The usual engine list; returns the integrator so tests can set its damping. `reach` [m] is
/// the contact detection distance (a small fraction of the mesh spacing).
inline std::shared_ptr<NmmIntegrator> standardEngines(Scene& scene, Real reach) {
  auto loop = std::make_shared<InteractionLoop>();
  loop->geom.reach = reach;
  auto integrator = std::make_shared<NmmIntegrator>();
  scene.engines = {std::make_shared<ForceResetter>(), std::make_shared<AabbCollider>(), loop,
                   integrator};
  return integrator;
}

/// Mass-weighted mean of a grain's patch vectors (2 DOFs per patch) [units of dofs].
inline Vec2 massMean(const GrainState& s, const Eigen::VectorXd& dofs) {
  Vec2 sum{0, 0};
  Real m = 0;
  for (Eigen::Index k = 0; k < dofs.size(); k += 2) {
    sum += s.mass[k] * Vec2(dofs[k], dofs[k + 1]);
    m += s.mass[k];
  }
  return sum / m;
}

/// The centroid displacement of a grain [m].
inline Vec2 centroidDisplacement(const Body& b) {
  return massMean(b.grain().state, b.grain().state.u);
}

/// The centroid velocity of a grain [m/s].
inline Vec2 centroidVelocity(const Body& b) { return massMean(b.grain().state, b.grain().state.v); }

}  // namespace capnmm::testing
