// SPDX-License-Identifier: MIT
#include "contact/Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

namespace {

void validatePhys(const ContactPhys& p) {
  if (!(p.kn > 0) || !std::isfinite(p.kn))
    throw inputError("kn: must be a finite number > 0 (got ", p.kn, " Pa)");
  if (!(p.ks >= 0) || !std::isfinite(p.ks))
    throw inputError("ks: must be a finite number >= 0 (got ", p.ks, " Pa)");
  if (!(p.tanFriction >= 0) || !std::isfinite(p.tanFriction))
    throw inputError("tan_friction: must be a finite number >= 0 (got ", p.tanFriction, ")");
  if (!(p.cohesion >= 0) || !std::isfinite(p.cohesion))
    throw inputError("cohesion: must be a finite number >= 0 (got ", p.cohesion, " Pa)");
}

}  // namespace

ContactForce Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty::apply(const VertexEdgeGeom& g,
                                                                   const ContactPhys& phys) {
  validatePhys(phys);
  ContactForce f;
  f.key = ContactKey::of(g);
  f.point = g.point;
  if (g.gap >= 0) {
    history_.erase(f.key);
    return f;
  }
  auto [it, fresh] = history_.try_emplace(f.key);
  it->second.pass = pass_;
  ShearHistory& h = it->second.history;
  if (fresh) h.tangentialPosition = g.tangentialPosition;
  const Real ds = g.tangentialPosition - h.tangentialPosition;
  h.tangentialPosition = g.tangentialPosition;
  f.normalForce = phys.kn * (-g.gap);
  const Real trial = h.shearForce - phys.ks * ds;
  const Real limit = phys.cohesion * g.length + f.normalForce * phys.tanFriction;
  if (std::abs(trial) <= limit) {
    h.shearForce = trial;
    h.state = ContactState::Locked;
  } else {
    h.shearForce = std::copysign(limit, trial);
    h.state = ContactState::Sliding;
    // Elastic predictor, plastic corrector: the excess spring stretch is slip.
    f.slipIncrement = phys.ks > 0 ? (std::abs(trial) - limit) / phys.ks : std::abs(ds);
    h.slip += f.slipIncrement;
    h.slipWork += limit * f.slipIncrement;
    slipWork_ += limit * f.slipIncrement;
  }
  f.state = h.state;
  f.shearForce = h.shearForce;
  f.forceOnVertexBody = f.normalForce * g.normal + f.shearForce * g.tangent;
  f.forceOnEdgeBody = -f.forceOnVertexBody;
  return f;
}

std::vector<ContactForce> Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty::applyAll(
    const std::vector<VertexEdgeGeom>& geoms, const ContactPhys& phys) {
  return applyAll(geoms, std::vector<ContactPhys>(geoms.size(), phys));
}

std::vector<ContactForce> Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty::applyAll(
    const std::vector<VertexEdgeGeom>& geoms, const std::vector<ContactPhys>& phys) {
  if (phys.size() != geoms.size())
    throw inputError("phys: needs one entry per contact (got ", phys.size(), " for ", geoms.size(),
                     " contacts)");
  std::vector<ContactForce> out;
  out.reserve(geoms.size());
  ++pass_;  // apply() stamps the histories it keeps with it
  for (std::size_t k = 0; k < geoms.size(); ++k) out.push_back(apply(geoms[k], phys[k]));
  for (auto it = history_.begin(); it != history_.end();)
    it = it->second.pass == pass_ ? std::next(it) : history_.erase(it);
  return out;
}

const ShearHistory* Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty::history(
    const ContactKey& key) const {
  auto it = history_.find(key);
  return it == history_.end() ? nullptr : &it->second.history;
}

}  // namespace capnmm
