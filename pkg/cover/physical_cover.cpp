// SPDX-License-Identifier: MIT
#include "cover/physical_cover.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "core/errors.hpp"
#include "geometry/polygon_clip.hpp"

namespace capnmm {

namespace {

// Pieces thinner than this fraction of their triangle's area are round-off from a grain edge or
// vertex lying on a mesh line or node, not material.
constexpr Real kSliverFraction = 1e-14;

std::vector<ManifoldElement> cutElements(const MathematicalCover& cover,
                                         const ConvexPolygon& grain) {
  const Aabb& box = grain.aabb();
  const Aabb& in = cover.coveredBox();
  if (box.lo.x() < in.lo.x() || box.lo.y() < in.lo.y() || box.hi.x() > in.hi.x() ||
      box.hi.y() > in.hi.y())
    throw inputError("grain: its bounding box (", box.lo.x(), ", ", box.lo.y(), ") - (", box.hi.x(),
                     ", ", box.hi.y(), ") m reaches outside the mathematical cover (", in.lo.x(),
                     ", ", in.lo.y(), ") - (", in.hi.x(), ", ", in.hi.y(), ") m");
  std::vector<ManifoldElement> elements;
  const Real mergeTol = 1e-13 * cover.spacing();
  for (std::size_t t : cover.trianglesNear(box)) {
    const auto v = cover.triangleVertices(t);
    std::vector<Vec2> piece = clipConvexRing({v[0], v[1], v[2]}, grain, mergeTol);
    if (piece.size() < 3) continue;
    const Real triangleArea = 0.5 * cross(v[1] - v[0], v[2] - v[0]);
    if (signedArea(piece) <= kSliverFraction * triangleArea) continue;
    elements.emplace_back(t, cover.triangle(t), v, std::move(piece));
  }
  return elements;
}

// Parameter interval [lo, hi] (0 at P, 1 at Q) of the element's vertices lying on segment PQ;
// lo > hi when none does.
std::pair<Real, Real> intervalOnEdge(const ManifoldElement& e, const Vec2& P, const Vec2& Q,
                                     Real tol) {
  const Vec2 d = Q - P;
  const Real len = d.norm();
  Real lo = 2, hi = -1;
  for (const Vec2& v : e.polygon())
    if (std::abs(cross(d, v - P)) <= tol * len) {
      const Real t = (v - P).dot(d) / (len * len);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
  return {lo, hi};
}

// The mesh node other than n shared by two triangles, or npos if they share only n.
std::size_t otherSharedNode(const std::array<std::size_t, 3>& a,
                            const std::array<std::size_t, 3>& b, std::size_t n) {
  for (std::size_t x : a)
    if (x != n && std::find(b.begin(), b.end(), x) != b.end()) return x;
  return PhysicalCover::npos;
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

PhysicalCover::PhysicalCover(const MathematicalCover& cover, const ConvexPolygon& grain)
    : PhysicalCover(cover, cutElements(cover, grain)) {}

PhysicalCover::PhysicalCover(const MathematicalCover& cover, std::vector<ManifoldElement> elements)
    : cover_(cover), elements_(std::move(elements)) {
  std::stable_sort(elements_.begin(), elements_.end(),
                   [](const ManifoldElement& a, const ManifoldElement& b) {
                     return a.triangle() < b.triangle();
                   });
  groupIntoPatches();
}

void PhysicalCover::groupIntoPatches() {
  // (node, element, local weight) for every weight of every element, grouped by node.
  std::vector<std::tuple<std::size_t, std::size_t, int>> uses;
  for (std::size_t e = 0; e < elements_.size(); ++e)
    for (int k = 0; k < 3; ++k) uses.emplace_back(elements_[e].nodes()[k], e, k);
  std::sort(uses.begin(), uses.end());

  const Real tol = 1e-10 * cover_.spacing();
  std::vector<std::size_t> parent;
  for (std::size_t a = 0; a < uses.size();) {
    const std::size_t node = std::get<0>(uses[a]);
    std::size_t b = a;
    while (b < uses.size() && std::get<0>(uses[b]) == node) ++b;
    // Union-find over the elements of this node's star: connected through a shared mesh edge
    // (node, m) on which both pieces have a common stretch of positive length.
    const std::size_t count = b - a;
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    const Vec2 P = cover_.node(node);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = i + 1; j < count; ++j) {
        const ManifoldElement& ei = elements_[std::get<1>(uses[a + i])];
        const ManifoldElement& ej = elements_[std::get<1>(uses[a + j])];
        const std::size_t m = otherSharedNode(ei.nodes(), ej.nodes(), node);
        if (m == npos) continue;
        const Vec2 Q = cover_.node(m);
        const auto [lo1, hi1] = intervalOnEdge(ei, P, Q, tol);
        const auto [lo2, hi2] = intervalOnEdge(ej, P, Q, tol);
        if ((std::min(hi1, hi2) - std::max(lo1, lo2)) * (Q - P).norm() > tol)
          parent[findRoot(parent, i)] = findRoot(parent, j);
      }
    // One patch per component, in order of first element.
    std::vector<std::size_t> patchOfRoot(count, npos);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t r = findRoot(parent, i);
      if (patchOfRoot[r] == npos) {
        patchOfRoot[r] = patches_.size();
        patches_.push_back({node, P, {}});
      }
      const auto [n, e, k] = uses[a + i];
      (void)n;
      elements_[e].patches_[k] = patchOfRoot[r];
      patches_[patchOfRoot[r]].elements.push_back(e);
    }
    a = b;
  }
}

Real PhysicalCover::area() const {
  Real a = 0;
  for (const auto& e : elements_) a += e.area();
  return a;
}

std::size_t PhysicalCover::elementAt(const Vec2& p) const {
  const Real tol = 1e-12 * cover_.spacing();
  const std::size_t t = cover_.locate(p);
  if (t != MathematicalCover::npos) {
    auto it = std::lower_bound(
        elements_.begin(), elements_.end(), t,
        [](const ManifoldElement& e, std::size_t tri) { return e.triangle() < tri; });
    for (; it != elements_.end() && it->triangle() == t; ++it)
      if (it->contains(p, tol)) return static_cast<std::size_t>(it - elements_.begin());
  }
  // p on a triangle edge may sit in the neighbour's piece.
  for (std::size_t e = 0; e < elements_.size(); ++e)
    if (elements_[e].contains(p, tol)) return e;
  return npos;
}

Vec2 PhysicalCover::displacementAt(const Eigen::VectorXd& u, const Vec2& p) const {
  const std::size_t e = elementAt(p);
  if (e == npos) throw std::out_of_range("PhysicalCover::displacementAt: point outside the grain");
  const ManifoldElement& el = elements_[e];
  Vec2 out(0, 0);
  for (int k = 0; k < 3; ++k) {
    const auto q = static_cast<Eigen::Index>(el.patches()[k]);
    out += el.weights().value(k, p) * Vec2(u[2 * q], u[2 * q + 1]);
  }
  return out;
}

Eigen::VectorXd PhysicalCover::patchValuesOf(const std::function<Vec2(const Vec2&)>& field) const {
  Eigen::VectorXd u(static_cast<Eigen::Index>(dofCount()));
  for (std::size_t p = 0; p < patches_.size(); ++p) {
    const Vec2 v = field(patches_[p].position);
    u[static_cast<Eigen::Index>(2 * p)] = v.x();
    u[static_cast<Eigen::Index>(2 * p + 1)] = v.y();
  }
  return u;
}

std::vector<PhysicalCover> physicalCovers(const MathematicalCover& cover,
                                          const std::vector<ConvexPolygon>& grains) {
  std::vector<PhysicalCover> out;
  out.reserve(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) try {
      out.emplace_back(cover, grains[i]);
    } catch (const InputError& e) {
      throw inputError("grains[", i, "].", e.what());
    }
  return out;
}

CoverCounts totalCounts(const std::vector<PhysicalCover>& covers) {
  CoverCounts c;
  for (const auto& pc : covers) c += pc.counts();
  return c;
}

}  // namespace capnmm
