// SPDX-License-Identifier: MIT
// AabbCollider.hpp: AabbCollider, the broad phase: pairs of bodies whose grown bounding boxes
// overlap, found on a uniform grid, never by testing all N^2 pairs.
#pragma once

#include "scene/engine.hpp"

namespace capnmm {

/// AabbCollider: fills scene.interactions.potentialPairs (i < j, ascending). Each box grows by
/// (margin + the largest detectionReach of the scene's engines) / 2 on every side.
class AabbCollider : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "AabbCollider"; }

  Real margin = 0;  ///< extra growth of the boxes, >= 0 [m]
};

}  // namespace capnmm
