// SPDX-License-Identifier: MIT
#include "integrator/cover_integrator.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "cover/cover_assembly.hpp"
#include "integrator/corotational_element.hpp"
#include "integrator/rigid_mode_damping.hpp"

namespace capnmm {

CoverIntegrator::CoverIntegrator(const PhysicalCover& cover, const ElasticMaterial& material,
                                 Real timeStep, DampingParameters damping)
    : cover_(cover), material_(material), dt_(timeStep), damping_(damping) {
  if (!std::isfinite(dt_) || dt_ <= 0)
    throw inputError("time_step: dt must be a finite number > 0 (got ", dt_, " s)");
  validate(damping_);
  referencePositions_.resize(2 * static_cast<Eigen::Index>(cover_.patches().size()));
  for (std::size_t p = 0; p < cover_.patches().size(); ++p)
    referencePositions_.segment<2>(2 * static_cast<Eigen::Index>(p)) = cover_.patches()[p].position;
  elements_.reserve(cover_.elements().size());
  for (const ManifoldElement& e : cover_.elements())
    elements_.push_back(
        {elementDofs(e),
         {e.weights().gradient(0), e.weights().gradient(1), e.weights().gradient(2)},
         e.area()});
}

void CoverIntegrator::updateForces(GrainState& state) const {
  if (state.u.size() != static_cast<Eigen::Index>(cover_.dofCount()))
    throw inputError("state: ", state.u.size(), " displacement DOFs for a cover with ",
                     cover_.dofCount());
  // internalForce(cover_, material_, state.u), the same sums from the compact element data,
  // gathered in state.force, then f_ext - f_int.
  Eigen::VectorXd& f = state.force;
  f.setZero(state.u.size());
  for (const ElementData& e : elements_) {
    ElementVector ue;
    for (int i = 0; i < 6; ++i) ue[i] = state.u[e.dofs[i]];
    const ElementVector fe = corotationalForce(e.gradients.data(), e.area, material_, ue);
    for (int i = 0; i < 6; ++i) f[e.dofs[i]] += fe[i];
  }
  f = state.externalForce - f;
  state.forcesCurrent = true;
}

void CoverIntegrator::halfKick(GrainState& s, bool first) const {
  // The damping work over a half step is d . (dt/2) v(n+1/2) (trapezoidal over the step).
  const Real h = 0.5 * dt_, alpha = damping_.localDamping, c = damping_.viscousDamping;
  Real work = 0;
  if (damping_.rigidModes && alpha > 0) {
    positions_ = referencePositions_ + s.u;
    rigidModeDampedForce(s.force, s.v, s.mass, positions_, alpha, damped_);
    for (Eigen::Index i = 0; i < s.v.size(); ++i)
      if (s.mass[i] > 0)
        work += halfKickWithDampedForce(s.v[i], s.mass[i], s.force[i], damped_[i], h, c, first);
  } else {
    for (Eigen::Index i = 0; i < s.v.size(); ++i)
      if (s.mass[i] > 0) work += dampedHalfKick(s.v[i], s.mass[i], s.force[i], h, alpha, c, first);
  }
  s.dampingDissipation -= work;
}

void CoverIntegrator::step(GrainState& s) const {
  beginStep(s);
  endStep(s);
}

void CoverIntegrator::beginStep(GrainState& s) const {
  if (!s.forcesCurrent) updateForces(s);
  halfKick(s, true);
  s.u += dt_ * s.v;
  s.midStep = true;
}

void CoverIntegrator::endStep(GrainState& s) const {
  updateForces(s);
  halfKick(s, false);
  s.midStep = false;
  s.time += dt_;
  ++s.steps;
}

void CoverIntegrator::run(GrainState& s, std::size_t count) const {
  for (std::size_t i = 0; i < count; ++i) step(s);
}

}  // namespace capnmm
