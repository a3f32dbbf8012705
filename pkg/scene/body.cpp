// SPDX-License-Identifier: MIT
#include "scene/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"
#include "cover/simplex_integration.hpp"
#include "integrator/critical_time_step.hpp"

namespace capnmm {

unsigned parseBlockedDofs(const std::string& letters, const std::string& field) {
  unsigned mask = 0;
  for (char c : letters) {
    if (c == 'x')
      mask |= kBlockX;
    else if (c == 'y')
      mask |= kBlockY;
    else if (c == 'Z')
      mask |= kBlockRotation;
    else
      throw inputError(field, ": letters must be among x, y, Z (2D: translations x, y and the ",
                       "rotation Z; got '", letters, "')");
  }
  return mask;
}

std::string blockedDofLetters(unsigned mask) {
  std::string s;
  if (mask & kBlockX) s += 'x';
  if (mask & kBlockY) s += 'y';
  if (mask & kBlockRotation) s += 'Z';
  return s;
}

Body::Body(BodyKind kind, const ConvexPolygon& shape, const GrainMat& contactMaterial)
    : kind_(kind), reference_(shape), contactMaterial_(contactMaterial) {
  contactMaterial_.validate();
}

std::shared_ptr<Body> Body::deformable(const ConvexPolygon& shape, const ElasticMaterial& material,
                                       const GrainMat& contactMaterial, Real spacing) {
  const MathematicalCover mesh(shape.aabb(), spacing);  // validates spacing
  std::shared_ptr<Body> b(new Body(BodyKind::Deformable, shape, contactMaterial));
  b->grain_ = std::make_unique<DeformableGrain>(shape, mesh, material, contactMaterial);
  const DeformableGrain& g = *b->grain_;
  b->trueMass_ = g.state.mass;
  b->rowSums_ = stiffnessRowSums(g.cover, g.material);
  b->refreshBounds();
  b->updateBoundary();
  return b;
}

std::shared_ptr<Body> Body::rigid(const ConvexPolygon& shape, Real density,
                                  const GrainMat& contactMaterial, unsigned blocked) {
  if (!std::isfinite(density) || density <= 0)
    throw inputError("density: must be a finite number > 0 (got ", density, " kg/m^3)");
  if (blocked & ~kBlockAll)
    throw inputError("blocked: mask ", blocked, " has bits other than x, y, Z");
  std::shared_ptr<Body> b(new Body(BodyKind::Rigid, shape, contactMaterial));
  b->density_ = density;
  b->rigid_.blocked = blocked;
  b->placeRigid();
  return b;
}

void Body::placeRigid() {
  const PolygonMoments m = polygonMoments(reference_.vertices(), reference_.vertex(0));
  const Vec2 c = m.centroid();
  rigid_.position = c;
  rigid_.angle = 0;
  rigid_.velocity.setZero();
  rigid_.angularVelocity = 0;
  rigid_.mass = massScale_ * density_ * m.area;
  rigid_.inertia = massScale_ * density_ * m.centralSecondMoment().trace();
  rigid_.steps = 0;
  local_.clear();
  for (const Vec2& v : reference_.vertices()) local_.push_back(v - c);
  updateBoundary();
}

void Body::reshape(const ConvexPolygon& shape) {
  if (grain_)
    throw std::logic_error("Body::reshape: body " + std::to_string(id) + " is deformable");
  reference_ = shape;
  placeRigid();
}

DeformableGrain& Body::grain() {
  if (!grain_) throw std::logic_error("Body::grain: body " + std::to_string(id) + " is rigid");
  return *grain_;
}

const DeformableGrain& Body::grain() const {
  if (!grain_) throw std::logic_error("Body::grain: body " + std::to_string(id) + " is rigid");
  return *grain_;
}

void Body::updateBoundary() {
  if (grain_) {  // DeformedBoundary::current, written in place
    const DeformedBoundary& boundary = grain_->boundary;
    current_.resize(boundary.size());
    for (std::size_t i = 0; i < current_.size(); ++i)
      current_[i] =
          boundary.reference()[i] + displacementAt(boundary.vertexWeights(i), grain_->state.u);
    return;
  }
  current_.resize(local_.size());
  for (std::size_t i = 0; i < local_.size(); ++i)
    current_[i] = rigid_.position + rotate(local_[i], rigid_.angle);
}

Aabb Body::bound() const {
  Aabb box{current_[0], current_[0]};
  for (const Vec2& p : current_) box.include(p);
  return box;
}

void Body::refreshBounds() {
  const DeformableGrain& g = *grain_;
  elasticFrequency2_ = 0;
  for (Eigen::Index i = 0; i < rowSums_.size(); ++i)
    elasticFrequency2_ = std::max(elasticFrequency2_, rowSums_[i] / g.state.mass[i]);
  grainPointMass_ = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < g.boundary.size(); ++i)
    grainPointMass_ =
        std::min(grainPointMass_, contactPointMass(g.boundary.vertexWeights(i), g.state));
}

Real Body::mass() const {
  if (grain_) return trueMass_.sum() / 2;
  return rigid_.mass / massScale_;
}

Real Body::massScale() const {
  return grain_ ? grain_->state.mass.sum() / trueMass_.sum() : massScale_;
}

void Body::setMassScale(Real factor) {
  if (!std::isfinite(factor) || factor < 1)
    throw inputError("mass_scale: must be a finite number >= 1 (got ", factor, ")");
  if (grain_) {
    grain_->state.mass = factor * trueMass_;
    grain_->state.forcesCurrent = false;
    refreshBounds();
    return;
  }
  const Real ratio = factor / massScale_;
  rigid_.mass *= ratio;
  rigid_.inertia *= ratio;
  massScale_ = factor;
}

void Body::raiseInertia(Real elasticLimit, Real contactFloor) {
  if (!(elasticLimit > 0) || !(contactFloor >= 0) || !std::isfinite(elasticLimit) ||
      !std::isfinite(contactFloor))
    throw inputError("raise_inertia: limits must be finite and > 0 (got ", elasticLimit, ", ",
                     contactFloor, ")");
  if (!grain_) throw inputError("raise_inertia: body ", id, " is rigid (use massScale)");
  Eigen::VectorXd& m = grain_->state.mass;
  m = trueMass_;
  const Real up = 1 + 1e-12;  // round the bounds up, so they hold after the divisions
  for (Eigen::Index i = 0; i < m.size(); ++i)
    m[i] = std::max(m[i], up * rowSums_[i] / elasticLimit);
  for (std::size_t v = 0; v < grain_->boundary.size(); ++v) {
    const PointWeights& w = grain_->boundary.vertexWeights(v);
    for (int k = 0; k < 3; ++k)
      if (w.weights[k] != 0)
        for (int d = 0; d < 2; ++d) {
          const auto i = static_cast<Eigen::Index>(2 * w.patches[k] + d);
          m[i] = std::max(m[i], up * contactFloor);
        }
  }
  for (Eigen::Index i = 0; i < m.size(); i += 2) m[i] = m[i + 1] = std::max(m[i], m[i + 1]);
  grain_->state.forcesCurrent = false;
  refreshBounds();
}

void Body::setInertia(const Eigen::VectorXd& mass) {
  if (!grain_) throw inputError("mass: body ", id, " is rigid (use massScale)");
  if (mass.size() != trueMass_.size())
    throw inputError("mass: ", mass.size(), " entries for a grain of ", trueMass_.size(), " DOFs");
  for (Eigen::Index i = 0; i < mass.size(); ++i)
    if (!(mass[i] >= trueMass_[i]) || !std::isfinite(mass[i]))
      throw inputError("mass[", i, "]: ", mass[i], " is below the true mass ", trueMass_[i]);
  grain_->state.mass = mass;
  grain_->state.forcesCurrent = false;
  refreshBounds();
}

bool Body::fixed() const { return grain_ ? fixedGrain_ : rigid_.blocked == kBlockAll; }

void Body::setFixed(bool fixed) {
  if (grain_) {
    fixedGrain_ = fixed;
    if (fixed) grain_->state.v.setZero();
  } else {
    rigid_.blocked = fixed ? kBlockAll : 0;
    if (fixed) rigid_.velocity.setZero(), rigid_.angularVelocity = 0;
  }
}

}  // namespace capnmm
