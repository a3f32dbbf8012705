// SPDX-License-Identifier: MIT
#include "scene/scene_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/scene.hpp"

namespace capnmm {

Real smallestPointMass(const Body& body) {
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  if (body.fixed()) return inf;
  if (body.isDeformable()) return body.grainPointMass();
  const RigidState& s = body.rigid();
  Real r2 = 0;
  for (const Vec2& p : body.current()) r2 = std::max(r2, (p - s.position).squaredNorm());
  Real inverse = 0;
  if ((s.blocked & (kBlockX | kBlockY)) != (kBlockX | kBlockY)) inverse += 1 / s.mass;
  if (!(s.blocked & kBlockRotation)) inverse += r2 / s.inertia;
  return inverse > 0 ? 1 / inverse : inf;
}

FrequencyBound frequencyBound(const Body& body, Real kn, Real springsPerPoint) {
  FrequencyBound b;
  if (body.fixed()) return b;
  b.elastic = body.elasticFrequency2();
  const Real m = smallestPointMass(body);
  if (kn > 0 && std::isfinite(m)) b.contact = 2 * springsPerPoint * kn / m;
  return b;
}

Real sceneContactStiffness(const Scene& scene) {
  Real kn = 0;
  for (const auto& e : scene.engines)
    if (e && !e->dead) kn = std::max(kn, e->contactStiffnessBound(scene));
  return kn;
}

Real sceneCriticalTimeStep(const Scene& scene) {
  const Real kn = sceneContactStiffness(scene);
  Real elastic = 0, contact = 0;
  for (const auto& b : scene.bodies()) {
    const FrequencyBound f = frequencyBound(*b, kn, scene.springsPerPoint);
    elastic = std::max(elastic, f.elastic);
    contact = std::max(contact, f.contact);
  }
  const Real omega2 = elastic + contact;
  return omega2 > 0 ? 2 / std::sqrt(omega2) : std::numeric_limits<Real>::infinity();
}

}  // namespace capnmm
