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
  if (!std::isfinite(verletDistance) || verletDistance < 0)
    throw inputError("verletDistance: must be a finite number >= 0 (got ", verletDistance,
                     " m)");
  Real reach = 0;
  for (const auto& e : scene.engines)
    if (e && !e->dead) reach = std::max(reach, e->detectionReach());
  const auto& bodies = scene.bodies();
  const Real growth = margin + reach;
  bool valid = verletDistance > 0 && growth == searchedGrowth_ &&
               searchedBodies_.size() == bodies.size();
  for (std::size_t i = 0; valid && i < bodies.size(); ++i)
    valid = searchedBodies_[i] == bodies[i].get() &&
            searchedBoxes_[i].contains(bodies[i]->bound());
  if (valid) return;  // every body inside its searched box: the pairs still cover all overlaps
  searchedBodies_.clear();
  searchedBoxes_.clear();
  std::vector<Aabb> boxes;
  boxes.reserve(bodies.size());
  for (const auto& b : bodies) {
    searchedBodies_.push_back(b.get());
    searchedBoxes_.push_back(b->bound().inflated(0.5 * verletDistance));
    boxes.push_back(searchedBoxes_.back().inflated(0.5 * growth));
  }
  searchedGrowth_ = growth;
  ++searches_;
  auto& pairs = scene.interactions.potentialPairs;
  pairs.clear();
  if (boxes.size() < 2) return;
  pairs = overlappingBoxPairs(boxes);
}

}  // namespace capnmm
