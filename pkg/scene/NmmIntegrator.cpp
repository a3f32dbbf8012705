// SPDX-License-Identifier: MIT
#include "scene/NmmIntegrator.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "integrator/corotational_forces.hpp"
#include "scene/scene.hpp"

namespace capnmm {

void NmmIntegrator::action(Scene& scene) {
  validate(damping);
  if (fire.enabled) validate(fire);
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
  for (std::size_t i = 0; i < bodies.size(); ++i) {  // integrators made before the threads
    const Body& b = *bodies[i];
    Slot& sl = slots_[i];
    if (b.isDeformable() && !b.fixed() && (sl.body != &b || !sl.integrator))
      sl.body = &b, sl.integrator = std::make_unique<CoverIntegrator>(
                        b.grain().cover, b.grain().material, dt, damping);
  }
  tallies_.assign(bodies.size(), Tally{});
  auto close = [&](std::size_t i) {
    Body& b = *bodies[i];
    if (b.isDeformable())
      closeGrainStep(scene, b, i, tallies_[i]);
    else
      closeRigidStep(scene, b, dt, tallies_[i]);
  };
  auto open = [&](std::size_t i, const FireMix* mix) {
    Body& b = *bodies[i];
    if (b.isDeformable())
      openGrainStep(b, i, mix);
    else
      openRigidStep(scene, b, dt, mix, tallies_[i]);
    b.updateBoundary();
  };
  if (!fire.enabled) {  // each body on its own: one pass
    parallelFor(bodies.size(), [&](std::size_t i) { close(i), open(i, nullptr); });
  } else {  // FIRE decides on the sums over all bodies between the two halves
    parallelFor(bodies.size(), close);
    FireSums sums;
    for (const Tally& t : tallies_) sums.add(t.fire);
    const FireMix mix = fireMix(sums, fire, fireState);
    parallelFor(bodies.size(), [&](std::size_t i) { open(i, &mix); });
  }
  Tally sum;
  for (const Tally& t : tallies_) {
    sum.netForceSum += t.netForceSum, sum.carriers += t.carriers;
    sum.kinetic += t.kinetic, sum.elastic += t.elastic, sum.gravity += t.gravity;
    sum.damping += t.damping, sum.boundaryWork += t.boundaryWork;
  }
  if (scene.trackEnergy) scene.energy.boundaryWork += sum.boundaryWork;
  Real contactSum = 0;
  std::size_t closed = 0;
  for (const ContactForce& f : scene.interactions.forces)
    if (f.state != ContactState::Open) contactSum += f.forceOnVertexBody.norm(), ++closed;
  if (closed > 0 && contactSum > 0)
    scene.unbalancedForce = (sum.netForceSum / static_cast<Real>(sum.carriers)) /
                            (contactSum / static_cast<Real>(closed));
  else
    scene.unbalancedForce = sum.netForceSum > 0 ? 1 : 0;
  if (scene.trackEnergy) {
    scene.energy.kinetic = sum.kinetic;
    scene.energy.elastic = sum.elastic;
    scene.energy.gravity = sum.gravity;
    scene.energy.damping = sum.damping;
  }
}

namespace {

// v <- mix(v) on one DOF; returns the kinetic energy it took out [J/m].
Real steered(Real& v, Real m, Real f, const FireMix& mix) {
  const Real before = v;
  v = mix.apply(v, m, f);
  return 0.5 * m * (before * before - v * v);
}

}  // namespace

void NmmIntegrator::closeGrainStep(const Scene& scene, Body& body, std::size_t slot,
                                   Tally& tally) const {
  DeformableGrain& g = body.grain();
  GrainState& s = g.state;
  const Eigen::VectorXd& weight = body.trueMass();  // gravity acts on the true mass
  if (scene.trackEnergy) {
    for (Eigen::Index k = 0; k < s.u.size(); k += 2)
      tally.gravity -= weight[k] * scene.gravity.dot(Vec2(s.u[k], s.u[k + 1]));
    tally.damping += s.dampingDissipation;
  }
  if (body.fixed()) {
    if (scene.trackEnergy) tally.elastic += elasticEnergy(g.cover, g.material, s.u);
    return;
  }
  const Slot& sl = slots_[slot];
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
    tally.netForceSum += std::sqrt(s.force[k] * s.force[k] + s.force[k + 1] * s.force[k + 1]),
        ++tally.carriers;
  if (fire.enabled)
    for (Eigen::Index i = 0; i < s.v.size(); ++i)
      if (s.mass[i] > 0) tally.fire.add(s.v[i], s.mass[i], s.force[i]);
  if (scene.trackEnergy) {
    tally.kinetic += kineticEnergy(s);
    tally.elastic += elasticEnergy(g.cover, g.material, s.u);
  }
}

void NmmIntegrator::openGrainStep(Body& body, std::size_t slot, const FireMix* mix) const {
  if (body.fixed()) return;
  GrainState& s = body.grain().state;
  if (mix)
    for (Eigen::Index i = 0; i < s.v.size(); ++i)
      if (s.mass[i] > 0) s.dampingDissipation += steered(s.v[i], s.mass[i], s.force[i], *mix);
  slots_[slot].integrator->beginStep(s);
}

namespace {

// A rigid body's three DOFs (x, y, rotation): free or not, velocity, net force, inertia.
struct RigidDofs {
  bool free[3];
  Real* velocity[3];
  Real force[3];
  Real inertia[3];
};

RigidDofs rigidDofs(const Scene& scene, Body& body) {
  RigidState& s = body.rigid();
  const Vec2 f = s.force + s.appliedForce + s.mass / body.massScale() * scene.gravity;
  return {{!(s.blocked & kBlockX), !(s.blocked & kBlockY), !(s.blocked & kBlockRotation)},
          {&s.velocity.x(), &s.velocity.y(), &s.angularVelocity},
          {f.x(), f.y(), s.torque + s.appliedTorque},
          {s.mass, s.mass, s.inertia}};
}

}  // namespace

void NmmIntegrator::closeRigidStep(const Scene& scene, Body& body, Real dt, Tally& tally) const {
  RigidState& s = body.rigid();
  const Real trueMass = s.mass / body.massScale();
  if (scene.trackEnergy) {
    // Work done on the grains by velocity-driven DOFs over this step: minus the contact force
    // on the body times its displacement.
    if (s.blocked & kBlockX) tally.boundaryWork -= s.force.x() * s.velocity.x() * dt;
    if (s.blocked & kBlockY) tally.boundaryWork -= s.force.y() * s.velocity.y() * dt;
    if (s.blocked & kBlockRotation) tally.boundaryWork -= s.torque * s.angularVelocity * dt;
  }
  const RigidDofs d = rigidDofs(scene, body);
  const Real h = 0.5 * dt, alpha = damping.localDamping, c = damping.viscousDamping;
  for (int k = 0; k < 3; ++k) {
    if (!d.free[k]) continue;
    if (s.steps > 0)
      tally.closingWork +=
          dampedHalfKick(*d.velocity[k], d.inertia[k], d.force[k], h, alpha, c, false);
  }
  const Vec2 freeForce{d.free[0] ? d.force[0] : 0, d.free[1] ? d.force[1] : 0};
  if (d.free[0] || d.free[1] || d.free[2]) {
    tally.netForceSum += freeForce.norm();
    ++tally.carriers;
  }
  if (fire.enabled)
    for (int k = 0; k < 3; ++k)
      if (d.free[k]) tally.fire.add(*d.velocity[k], d.inertia[k], d.force[k]);
  if (scene.trackEnergy) {  // free DOFs only: driven ones are the boundary's business
    const Vec2 moved = s.position - body.reference().centroid();
    for (int k = 0; k < 3; ++k)
      if (d.free[k]) tally.kinetic += 0.5 * d.inertia[k] * *d.velocity[k] * *d.velocity[k];
    for (int k = 0; k < 2; ++k)
      if (d.free[k]) tally.gravity -= trueMass * scene.gravity[k] * moved[k];
  }
}

void NmmIntegrator::openRigidStep(const Scene& scene, Body& body, Real dt, const FireMix* mix,
                                  Tally& tally) const {
  RigidState& s = body.rigid();
  const RigidDofs d = rigidDofs(scene, body);
  const Real h = 0.5 * dt, alpha = damping.localDamping, c = damping.viscousDamping;
  Real work = tally.closingWork;
  for (int k = 0; k < 3; ++k) {
    if (!d.free[k]) continue;
    if (mix) s.dampingDissipation += steered(*d.velocity[k], d.inertia[k], d.force[k], *mix);
    work += dampedHalfKick(*d.velocity[k], d.inertia[k], d.force[k], h, alpha, c, true);
  }
  s.dampingDissipation -= work;
  if (scene.trackEnergy) tally.damping += s.dampingDissipation;
  s.position += dt * s.velocity;
  s.angle += dt * s.angularVelocity;
  ++s.steps;
}

}  // namespace capnmm
