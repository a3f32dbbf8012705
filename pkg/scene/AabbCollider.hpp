// SPDX-License-Identifier: MIT
// AabbCollider.hpp: AabbCollider, the broad phase: pairs of bodies whose grown bounding boxes
// overlap, found on a uniform grid, never by testing all N^2 pairs.
#pragma once

#include <vector>

#include "geometry/convex_polygon.hpp"
#include "scene/engine.hpp"

namespace capnmm {

class Body;

/// AabbCollider: fills scene.interactions.potentialPairs (i < j, ascending). Each box grows by
/// (margin + the largest detectionReach of the scene's engines) / 2 on every side. With
/// verletDistance > 0 the pairs are found for boxes grown by verletDistance / 2 more and kept
/// while every body's bounding box stays inside its box of that search (a Verlet list): the
/// list is then a superset of this step's overlapping pairs, and the extra pairs are beyond the
/// reach of every contact and bridge law, so the contacts are the same.
class AabbCollider : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "AabbCollider"; }
  Real margin = 0;          ///< extra growth of the boxes, >= 0 [m]
  Real verletDistance = 0;  ///< extra growth kept between searches, >= 0; 0: search every step [m]
  long searches() const { return searches_; }  ///< pair searches so far [-]

 private:
  std::vector<const Body*> searchedBodies_;  // the bodies of the last search
  std::vector<Aabb> searchedBoxes_;          // their boxes then, grown by verletDistance / 2
  Real searchedGrowth_ = -1;                 // margin + reach then [m]
  long searches_ = 0;
};

}  // namespace capnmm
