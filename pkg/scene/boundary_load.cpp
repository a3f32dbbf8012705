// SPDX-License-Identifier: MIT
#include "scene/boundary_load.hpp"

#include <algorithm>
#include <limits>

namespace capnmm {

BoundaryLoad boundaryLoadAt(const Body& body, const Vec2& point, const Vec2& force) {
  const std::vector<Vec2>& x = body.current();
  BoundaryLoad best;
  best.body = body.id;
  best.force = force;
  Real nearest = std::numeric_limits<Real>::infinity();
  for (std::size_t e = 0; e < x.size(); ++e) {
    const Vec2 a = x[e], d = x[(e + 1) % x.size()] - a;
    const Real len2 = d.squaredNorm();
    const Real t = len2 > 0 ? std::clamp((point - a).dot(d) / len2, Real(0), Real(1)) : 0;
    const Real dist = (a + t * d - point).squaredNorm();
    if (dist < nearest) nearest = dist, best.edge = e, best.t = t;
  }
  return best;
}

void applyBoundaryLoad(const BoundaryLoad& load, Body& body) {
  const std::size_t a = load.edge, b = (load.edge + 1) % body.current().size();
  if (body.isDeformable()) {
    DeformableGrain& g = body.grain();
    if (load.t != 1)
      addPointForce(g.boundary.vertexWeights(a), (1 - load.t) * load.force, g.state.externalForce);
    if (load.t != 0)
      addPointForce(g.boundary.vertexWeights(b), load.t * load.force, g.state.externalForce);
    g.state.forcesCurrent = false;
    return;
  }
  RigidState& s = body.rigid();
  const Vec2 p = (1 - load.t) * body.current()[a] + load.t * body.current()[b];
  s.force += load.force;
  s.torque += cross(p - s.position, load.force);
}

}  // namespace capnmm
