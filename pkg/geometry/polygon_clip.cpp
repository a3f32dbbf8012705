// SPDX-License-Identifier: MIT
#include "geometry/polygon_clip.hpp"

namespace capnmm {

std::vector<Vec2> clipConvexRing(const std::vector<Vec2>& subject, const ConvexPolygon& clip,
                                 Real mergeTol) {
  std::vector<Vec2> out = subject, next;
  for (std::size_t i = 0; i < clip.size() && out.size() >= 3; ++i) {
    const Vec2& p = clip.vertex(i);
    const Vec2& n = clip.normal(i);  // outward: inside is n.(x - p) <= 0
    next.clear();
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Vec2& s = out[k];
      const Vec2& e = out[(k + 1) % out.size()];
      const Real ds = n.dot(s - p), de = n.dot(e - p);
      if (ds <= 0) next.push_back(s);
      if ((ds < 0 && de > 0) || (ds > 0 && de < 0)) next.push_back(s + (e - s) * (ds / (ds - de)));
    }
    out.swap(next);
  }
  // Merge coincident consecutive points (a vertex on a clip line is produced twice).
  std::vector<Vec2> merged;
  for (const Vec2& q : out)
    if (merged.empty() || (q - merged.back()).norm() > mergeTol) merged.push_back(q);
  while (merged.size() > 1 && (merged.front() - merged.back()).norm() <= mergeTol)
    merged.pop_back();
  return merged;
}

}  // namespace capnmm
