// SPDX-License-Identifier: MIT
#include "contact/contact_detection.hpp"

#include "core/errors.hpp"
#include "geometry/aabb_grid.hpp"

namespace capnmm {

std::vector<VertexEdgeGeom> detectContacts(const std::vector<std::vector<Vec2>>& bodies,
                                           const Ig2_Polygon_Polygon_VertexEdgeGeom& ig) {
  ig.validate();
  std::vector<Aabb> boxes;
  boxes.reserve(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].empty()) throw inputError("bodies[", i, "]: has no vertices");
    Aabb box{bodies[i][0], bodies[i][0]};
    for (const Vec2& p : bodies[i]) box.include(p);
    boxes.push_back(box.inflated(0.5 * ig.reach));
  }
  std::vector<VertexEdgeGeom> out;
  if (bodies.size() < 2) return out;
  const AabbGrid grid(boxes, suggestedCellSize(boxes, 1e-12));
  for (const auto& [i, j] : grid.overlappingPairs()) {
    const auto c =
        ig(bodies[static_cast<std::size_t>(i)], i, bodies[static_cast<std::size_t>(j)], j);
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

}  // namespace capnmm
