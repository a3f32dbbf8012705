// SPDX-License-Identifier: MIT
// skeleton_generator.hpp: a soil skeleton of random convex polygons with a target grading and
// porosity, from a capacity-constrained power diagram whose cells are cut to the grains.
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton/grading.hpp"
#include "skeleton/grain_size_distribution.hpp"

namespace capnmm {

/// How a power cell becomes its grain.
enum class GrainCut {
  Contact,  ///< chosen neighbours keep their shared edge and touch; the other edges move inward
  Shrink,   ///< the cell scaled about its centroid: every pair of neighbours is left a gap
};

/// Inputs of generateSkeleton besides the grading.
struct SkeletonOptions {
  Real width = 0;          ///< box [0, width] x [0, height]: width [m]
  Real height = 0;         ///< box height [m]
  Real porosity = 0.21;    ///< target void area / box area, in (0, 1)
  std::uint64_t seed = 0;  ///< random seed: the same seed gives the same skeleton
  int relaxations = 10;    ///< Lloyd steps (sites moved to their cell centroids), >= 0
  Real minEdge = 0.1;      ///< shortest edge made by the cut, or contact, times d, in [0, 0.5)
  GrainCut cut = GrainCut::Contact;
  int maxContacts = 4;  ///< Contact: most neighbours a grain is made to touch, in [1, 12]
  GrainSizeMeasure size = GrainSizeMeasure::Area;  ///< the size the grading refers to
};

/// Two grains touching along a segment of the cell edge they share.
struct GrainContact {
  int first = 0, second = 0;  ///< grain indices, first < second
  Real length = 0;            ///< length of the touching segment [m], > 0
};

/// A generated skeleton and what it achieved.
struct Skeleton {
  std::vector<std::vector<Vec2>> grains;  ///< convex, anticlockwise vertices [m]
  std::vector<Real> sizes;                ///< grain sizes in options.size [m]
  Real porosity = 0;                      ///< 1 - sum of grain areas / box area
  Real d10 = 0, d50 = 0, d60 = 0;         ///< sizes at 10, 50, 60 % mass (area) passing [m]
  std::vector<GrainContact> contacts;     ///< touching pairs, by first then second grain
  Real cellAreaError = 0;                 ///< max relative cell-area error of the weight fit
  int newtonIterations = 0;               ///< Newton steps of the weight fits, of the pass kept
  int passes = 1;                         ///< generations run to meet the grading in options.size
};

/// Draws N grain sizes from `grading` (N = solid area / mean grain area by number, stratified
/// sampling, scaled to the exact solid area (1 - porosity) * box area), places N random sites,
/// fits the power-diagram weights so that cell i has area A_i / (1 - porosity) while Lloyd steps
/// make the cells round, then cuts each cell to its grain's area A_i. Contact (default): pairs of
/// neighbours are chosen to touch, longest shared cell edge (over d) first, at most maxContacts per
/// grain and leaving every grain a free edge; each grain keeps its contact and box edges and moves
/// its free edges inward (contactCut); a chosen contact left shorter than minEdge * d is given
/// up and the freed places are offered to the pairs not yet tried. Shrink: short cell edges are cut
/// off and the cell is scaled about its centroid (no contacts). Grains lie inside their cells, so
/// they never overlap. Throws InputError naming the option on bad input.
///
/// Sizes: `grading` is in options.size. Area: the grains are made with exactly the drawn
/// area-equivalent sizes (one pass). FeretMax, FeretMin: a grain's caliper size is known only
/// once it is cut, so the skeleton is made (same seed) for the area-equivalent grading
/// grading.stretched(f, s), f = s = 1 first; each pass measures d50 and d60/d10 in the measure
/// (mass = area), and the next takes the f and s that would meet the target with the gains
/// (achieved d50 / f, ln(achieved d60/d10) / s) averaged over the passes so far. It stops when
/// d50 is within 0.5 % and d60/d10 within 1 %, or after 8 passes, and returns the closest pass
/// (Skeleton::passes). The grain count follows from the solid area and the stretched grading.
Skeleton generateSkeleton(const GrainSizeDistribution& grading, const SkeletonOptions& options);

}  // namespace capnmm
