// SPDX-License-Identifier: MIT
#include "scene/NmmIntegrator.hpp"

#include <cmath>

#include "integrator/corotational_forces.hpp"
#include "scene/scene.hpp"

namespace capnmm {

void NmmIntegrator::action(Scene& scene) {
  validate(damping);
  const Real dt = scene.timeStep();
  if (!(dt > 0)) return;
  const auto& bodies = scene.bodies();
  if (slots_.size() != bodies.size() || slotsDt_ != dt ||
      slotsDamping_.localDamping != damping.localDamping ||
      slotsDamping_.viscousDamping != damping.viscousDamping ||
      slotsDamping_.rigidModes != damping.rigidModes) {
    slots_.resize(bodies.size());
    for (Slot& s : slots_) s.body = nullptr;
    slotsDt_ = dt;
    slotsDamping_ = damping;
  }
  netForceSum_ = 0;
  carriers_ = 0;
  kinetic_ = elastic_ = gravity_ = damping_ = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    Body& b = *bodies[i];
    if (b.isDeformable())
      integrateGrain(scene, b, i, dt);
    else
      integrateRigid(scene, b, dt);
    b.updateBoundary();
  }
  Real contactSum = 0;
  std::size_t closed = 0;
  for (const ContactForce& f : scene.interactions.forces)
    if (f.state != ContactState::Open) contactSum += f.forceOnVertexBody.norm(), ++closed;
  if (closed > 0 && contactSum > 0)
    scene.unbalancedForce =
        (netForceSum_ / static_cast<Real>(carriers_)) / (contactSum / static_cast<Real>(closed));
  else
    scene.unbalancedForce = netForceSum_ > 0 ? 1 : 0;
  if (scene.trackEnergy) {
    scene.energy.kinetic = kinetic_;
    scene.energy.elastic = elastic_;
    scene.energy.gravity = gravity_;
    scene.energy.damping = damping_;
  }
}

void NmmIntegrator::integrateGrain(Scene& scene, Body& body, std::size_t slot, Real dt) {
  DeformableGrain& g = body.grain();
  GrainState& s = g.state;
  const Eigen::VectorXd& weight = body.trueMass();  // gravity acts on the true mass
  if (scene.trackEnergy) {
    for (Eigen::Index k = 0; k < s.u.size(); k += 2)
      gravity_ -= weight[k] * scene.gravity.dot(Vec2(s.u[k], s.u[k + 1]));
    damping_ += s.dampingDissipation;
  }
  if (body.fixed()) {
    if (scene.trackEnergy) elastic_ += elasticEnergy(g.cover, g.material, s.u);
    return;
  }
  Slot& sl = slots_[slot];
  if (sl.body != &body || !sl.integrator)
    sl.body = &body,
    sl.integrator = std::make_unique<CoverIntegrator>(g.cover, g.material, dt, damping);
  for (Eigen::Index k = 0; k < s.u.size(); k += 2) {
    s.externalForce[k] += weight[k] * scene.gravity.x();
    s.externalForce[k + 1] += weight[k + 1] * scene.gravity.y();
  }
  if (s.midStep)
    sl.integrator->endStep(s);  // v(n), f(n)
  else
    sl.integrator->updateForces(s);
  // |f| as sqrt(fx^2 + fy^2), not std::hypot: several times cheaper, equal to round-off at
  // force scales (no overflow below 1e154 N/m).
  for (Eigen::Index k = 0; k < s.u.size(); k += 2)
    netForceSum_ += std::sqrt(s.force[k] * s.force[k] + s.force[k + 1] * s.force[k + 1]),
        ++carriers_;
  if (scene.trackEnergy) {
    kinetic_ += kineticEnergy(s);
    elastic_ += elasticEnergy(g.cover, g.material, s.u);
  }
  sl.integrator->beginStep(s);
}

void NmmIntegrator::integrateRigid(Scene& scene, Body& body, Real dt) {
  RigidState& s = body.rigid();
  const Real trueMass = s.mass / body.massScale();
  if (scene.trackEnergy) {
    // Work done on the grains by velocity-driven DOFs over this step: minus the contact force
    // on the body times its displacement.
    if (s.blocked & kBlockX) scene.energy.boundaryWork -= s.force.x() * s.velocity.x() * dt;
    if (s.blocked & kBlockY) scene.energy.boundaryWork -= s.force.y() * s.velocity.y() * dt;
    if (s.blocked & kBlockRotation) scene.energy.boundaryWork -= s.torque * s.angularVelocity * dt;
  }
  const Vec2 f = s.force + s.appliedForce + trueMass * scene.gravity;
  const Real torque = s.torque + s.appliedTorque;
  const Real h = 0.5 * dt, alpha = damping.localDamping, c = damping.viscousDamping;
  Real work = 0;
  const bool free[3] = {!(s.blocked & kBlockX), !(s.blocked & kBlockY),
                        !(s.blocked & kBlockRotation)};
  Real* velocity[3] = {&s.velocity.x(), &s.velocity.y(), &s.angularVelocity};
  const Real force[3] = {f.x(), f.y(), torque};
  const Real inertia[3] = {s.mass, s.mass, s.inertia};
  for (int k = 0; k < 3; ++k) {
    if (!free[k]) continue;
    if (s.steps > 0) work += dampedHalfKick(*velocity[k], inertia[k], force[k], h, alpha, c, false);
  }
  Vec2 freeForce{free[0] ? f.x() : 0, free[1] ? f.y() : 0};
  if (free[0] || free[1] || free[2]) {
    netForceSum_ += freeForce.norm();
    ++carriers_;
  }
  if (scene.trackEnergy) {  // free DOFs only: driven ones are the boundary's business
    const Vec2 moved = s.position - body.reference().centroid();
    for (int k = 0; k < 3; ++k)
      if (free[k]) kinetic_ += 0.5 * inertia[k] * *velocity[k] * *velocity[k];
    for (int k = 0; k < 2; ++k)
      if (free[k]) gravity_ -= trueMass * scene.gravity[k] * moved[k];
  }
  for (int k = 0; k < 3; ++k)
    if (free[k]) work += dampedHalfKick(*velocity[k], inertia[k], force[k], h, alpha, c, true);
  s.dampingDissipation -= work;
  if (scene.trackEnergy) damping_ += s.dampingDissipation;
  s.position += dt * s.velocity;
  s.angle += dt * s.angularVelocity;
  ++s.steps;
}

}  // namespace capnmm
