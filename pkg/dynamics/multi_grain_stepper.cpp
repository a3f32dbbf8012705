// SPDX-License-Identifier: MIT
#include "dynamics/multi_grain_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/contact_detection.hpp"
#include "dynamics/contact_transfer.hpp"
#include "integrator/critical_time_step.hpp"

namespace capnmm {

DeformableGrain::DeformableGrain(const ConvexPolygon& reference_, const MathematicalCover& mesh,
                                 const ElasticMaterial& material_, const GrainMat& contactMaterial_)
    : reference(reference_),
      cover(mesh, reference_),
      material(material_),
      contactMaterial(contactMaterial_),
      boundary(cover, reference_),
      state(makeGrainState(cover, material_)) {}

Real contactPointMass(const PointWeights& pw, const GrainState& s) {
  Real inverse = 0;
  for (int k = 0; k < 3; ++k) {
    const Real m = s.mass[static_cast<Eigen::Index>(2 * pw.patches[k])];
    if (pw.weights[k] != 0) inverse += pw.weights[k] * pw.weights[k] / m;
  }
  return 1 / inverse;
}

Real coupledTimeStep(const std::vector<DeformableGrain>& grains, const MultiGrainOptions& options) {
  Real omega2 = 0, mMin = std::numeric_limits<Real>::infinity(), kn = 0;
  for (const DeformableGrain& g : grains) {
    omega2 = std::max(omega2, std::pow(maxFrequencyBound(g.cover, g.material), 2));
    for (std::size_t i = 0; i < g.boundary.size(); ++i)
      mMin = std::min(mMin, contactPointMass(g.boundary.vertexWeights(i), g.state));
    for (const DeformableGrain& o : grains)
      kn = std::max(kn, options.ip2(g.contactMaterial, o.contactMaterial).kn);
  }
  if (kn > 0 && std::isfinite(mMin)) omega2 += 2 * options.springsPerPoint * kn / mMin;
  return options.safety * 2 / std::sqrt(omega2);
}

MultiGrainStepper::MultiGrainStepper(std::vector<DeformableGrain> grains, MultiGrainOptions options)
    : grains_(std::move(grains)), options_(options) {
  options_.ig.validate();
  options_.ip2.validate();
  dt_ = coupledTimeStep(grains_, options_);
  integrators_.reserve(grains_.size());
  for (const DeformableGrain& g : grains_)
    integrators_.emplace_back(g.cover, g.material, dt_, options_.damping);
}

void MultiGrainStepper::refreshContacts() {
  std::vector<std::vector<Vec2>> bodies;
  bodies.reserve(grains_.size());
  for (const DeformableGrain& g : grains_) bodies.push_back(g.boundary.current(g.state.u));
  geoms_ = detectContacts(bodies, options_.ig);
  phys_.clear();
  for (const VertexEdgeGeom& c : geoms_)
    phys_.push_back(
        options_.ip2(grains_[c.vertexBody].contactMaterial, grains_[c.edgeBody].contactMaterial));
  forces_ = law_.applyAll(geoms_, phys_);
  for (DeformableGrain& g : grains_) {
    g.state.externalForce.setZero();
    g.state.forcesCurrent = false;
  }
  for (std::size_t k = 0; k < geoms_.size(); ++k) {
    DeformableGrain& a = grains_[geoms_[k].vertexBody];
    DeformableGrain& b = grains_[geoms_[k].edgeBody];
    addContactForce(geoms_[k], forces_[k], a.boundary, b.boundary, a.state.externalForce,
                    b.state.externalForce);
  }
  contactsCurrent_ = true;
}

void MultiGrainStepper::step() {
  if (!contactsCurrent_) refreshContacts();
  for (std::size_t g = 0; g < grains_.size(); ++g) integrators_[g].beginStep(grains_[g].state);
  refreshContacts();
  for (std::size_t g = 0; g < grains_.size(); ++g) integrators_[g].endStep(grains_[g].state);
  time_ += dt_;
}

void MultiGrainStepper::run(std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) step();
}

Real MultiGrainStepper::contactEnergy() const {
  Real e = 0;
  for (std::size_t k = 0; k < geoms_.size(); ++k) e += contactSpringEnergy(geoms_[k], phys_[k]);
  return e;
}

}  // namespace capnmm
