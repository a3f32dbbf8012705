// SPDX-License-Identifier: MIT
// physical_cover.hpp: PhysicalCover, the physical patches (DOFs) and manifold elements of one
// grain, cut from a MathematicalCover; patches are never shared between grains.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

#include "cover/manifold_element.hpp"
#include "cover/mathematical_cover.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm {

/// PhysicalPatch: one connected piece of (mathematical patch ∩ grain) with a constant cover
/// function, i.e. two displacement DOFs (x, y) [m].
struct PhysicalPatch {
  std::size_t node = 0;               ///< mesh node at the centre of the mathematical patch
  Vec2 position{0, 0};                ///< that node's position [m]
  std::vector<std::size_t> elements;  ///< ids of the manifold elements this patch weights
};

/// Numbers of physical patches and manifold elements (of one grain, or summed over grains).
struct CoverCounts {
  std::size_t physicalPatches = 0;
  std::size_t manifoldElements = 0;
  CoverCounts& operator+=(const CoverCounts& o) {
    physicalPatches += o.physicalPatches;
    manifoldElements += o.manifoldElements;
    return *this;
  }
};

/// PhysicalCover: the manifold elements of one grain and their physical patches; patch p owns
/// DOFs 2p (x) and 2p+1 (y), so a displacement vector u [m] has dofCount() entries.
class PhysicalCover {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Cuts every mesh triangle by `grain` (one element per nonempty triangle ∩ grain). Throws
  /// InputError if the grain reaches outside cover.coveredBox().
  PhysicalCover(const MathematicalCover& cover, const ConvexPolygon& grain);
  /// Groups given element pieces (any body, e.g. several pieces per triangle) into patches: two
  /// pieces sharing a mesh node belong to the same patch of that node when they are connected
  /// through pieces of its star that meet along a mesh edge (a length > 1e-10 h, not a point).
  PhysicalCover(const MathematicalCover& cover, std::vector<ManifoldElement> elements);

  const MathematicalCover& mathematicalCover() const { return cover_; }
  const std::vector<PhysicalPatch>& patches() const { return patches_; }
  const std::vector<ManifoldElement>& elements() const { return elements_; }
  std::size_t dofCount() const { return 2 * patches_.size(); }
  CoverCounts counts() const { return {patches_.size(), elements_.size()}; }
  /// Sum of the element areas [m^2].
  Real area() const;

  /// Id of an element containing p (within 1e-12 h), npos if none.
  std::size_t elementAt(const Vec2& p) const;
  /// u(p) = sum_k w_k(p) u_{patch k} [m] in the element containing p; throws std::out_of_range
  /// if p is not in the grain.
  Vec2 displacementAt(const Eigen::VectorXd& u, const Vec2& p) const;
  /// DOF vector whose patch values are field(patch position): exact for linear fields [m].
  Eigen::VectorXd patchValuesOf(const std::function<Vec2(const Vec2&)>& field) const;

 private:
  void groupIntoPatches();

  MathematicalCover cover_;
  std::vector<ManifoldElement> elements_;  // ascending triangle id
  std::vector<PhysicalPatch> patches_;     // ascending node id
};

/// Physical covers of several grains on one mathematical cover, in grain order.
std::vector<PhysicalCover> physicalCovers(const MathematicalCover& cover,
                                          const std::vector<ConvexPolygon>& grains);

/// Counts summed over grains.
CoverCounts totalCounts(const std::vector<PhysicalCover>& covers);

}  // namespace capnmm
