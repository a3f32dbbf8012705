// SPDX-License-Identifier: MIT
// skeleton_generator.hpp: a soil skeleton of random convex polygons with a target grading and
// porosity, from a capacity-constrained power diagram whose cells are shrunk to the grains.
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton/grain_size_distribution.hpp"

namespace capnmm {

/// Inputs of generateSkeleton besides the grading.
struct SkeletonOptions {
  Real width = 0;          ///< box [0, width] x [0, height]: width [m]
  Real height = 0;         ///< box height [m]
  Real porosity = 0.21;    ///< target void area / box area, in (0, 1)
  std::uint64_t seed = 0;  ///< random seed: the same seed gives the same skeleton
  int relaxations = 10;    ///< Lloyd steps (sites moved to their cell centroids), >= 0
  Real minEdge = 0.1;      ///< cell edges shorter than minEdge * d are cut off, in [0, 0.5)
};

/// A generated skeleton and what it achieved.
struct Skeleton {
  std::vector<std::vector<Vec2>> grains;  ///< convex, anticlockwise vertices [m]
  std::vector<Real> sizes;                ///< area-equivalent diameters sqrt(4 A / pi) [m]
  Real porosity = 0;                      ///< 1 - sum of grain areas / box area
  Real d10 = 0, d50 = 0, d60 = 0;         ///< sizes at 10, 50, 60 % mass passing [m]
  Real cellAreaError = 0;                 ///< max relative cell-area error of the weight fit
  int newtonIterations = 0;               ///< Newton steps of the weight fits, in total
};

/// Draws N grain sizes from `grading` (N = solid area / mean grain area by number, stratified
/// sampling, scaled to the exact solid area (1 - porosity) * box area), places N random sites,
/// fits the power-diagram weights so that cell i has area A_i / (1 - porosity) while Lloyd steps
/// make the cells round, cuts off short cell edges, then shrinks each cell about its centroid to
/// its grain's area A_i. Grains lie inside their cells, so they never overlap. Throws InputError
/// naming the option on bad input.
Skeleton generateSkeleton(const GrainSizeDistribution& grading, const SkeletonOptions& options);

}  // namespace capnmm
