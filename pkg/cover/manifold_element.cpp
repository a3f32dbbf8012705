// SPDX-License-Identifier: MIT
#include "cover/manifold_element.hpp"

namespace capnmm {

ManifoldElement::ManifoldElement(std::size_t triangle, const std::array<std::size_t, 3>& nodes,
                                 const std::array<Vec2, 3>& vertices, std::vector<Vec2> polygon)
    : triangle_(triangle), nodes_(nodes), polygon_(std::move(polygon)), weights_(vertices) {
  // Moments about the first vertex: no cancellation from the absolute position.
  const PolygonMoments m = polygonMoments(polygon_, polygon_.front());
  area_ = m.area;
  centroid_ = m.centroid();
  secondMoment_ = m.centralSecondMoment();
}

bool ManifoldElement::contains(const Vec2& p, Real tol) const {
  for (std::size_t i = 0, n = polygon_.size(); i < n; ++i) {
    const Vec2 e = polygon_[(i + 1) % n] - polygon_[i];
    if (cross(e, p - polygon_[i]) < -tol * e.norm()) return false;
  }
  return true;
}

}  // namespace capnmm
