// SPDX-License-Identifier: MIT
#include "scene/AabbCollider.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "geometry/aabb_pairs.hpp"
#include "scene/scene.hpp"

namespace capnmm {

void AabbCollider::action(Scene& scene) {
  if (!std::isfinite(margin) || margin < 0)
    throw inputError("margin: must be a finite number >= 0 (got ", margin, " m)");
  Real reach = 0;
  for (const auto& e : scene.engines)
    if (e && !e->dead) reach = std::max(reach, e->detectionReach());
  const Real grow = 0.5 * (margin + reach);
  std::vector<Aabb> boxes;
  boxes.reserve(scene.bodies().size());
  for (const auto& b : scene.bodies()) boxes.push_back(b->bound().inflated(grow));
  auto& pairs = scene.interactions.potentialPairs;
  pairs.clear();
  if (boxes.size() < 2) return;
  pairs = overlappingBoxPairs(boxes);
}

}  // namespace capnmm
