// SPDX-License-Identifier: MIT
// power_weight_fit.hpp: weights of a power diagram that give every cell a prescribed area
// (damped Newton on the cell areas).
#pragma once

#include <vector>

#include "skeleton/power_diagram.hpp"

namespace capnmm {

/// Outcome of fitPowerWeights.
struct PowerWeightFit {
  std::vector<Real> weights;     ///< [m^2]
  std::vector<PowerCell> cells;  ///< the diagram for `weights`
  Real maxRelativeError = 0;     ///< max_i |A_i - target_i| / target_i
  int iterations = 0;            ///< Newton steps taken
};

/// Weights such that cell i of the power diagram of `sites` in `box` has area `targets[i]`
/// [m^2] (the targets must sum to the box area). Damped Newton from `weights`, whose cells must
/// all be non-empty (zero weights always qualify): the Jacobian dA_i/dw_j is minus
/// |edge_ij| / (2 |p_i - p_j|) for neighbours j, its row sum on the diagonal; a step is halved
/// until every cell keeps at least half of its smallest start or target area and the total
/// area error has fallen. Stops at `tolerance` (relative, per cell) or after `maxIterations`.
PowerWeightFit fitPowerWeights(const std::vector<Vec2>& sites, const std::vector<Real>& targets,
                               const Aabb& box, std::vector<Real> weights, Real tolerance,
                               int maxIterations);

}  // namespace capnmm
