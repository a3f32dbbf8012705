// SPDX-License-Identifier: MIT
#include "cover/mathematical_cover.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace capnmm {

namespace {

// Beyond this many nodes per direction the index arithmetic and any use of the mesh are
// pointless; it also catches h absurdly small for the box.
constexpr Real kMaxNodesPerDirection = 1e7;

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

MathematicalCover::MathematicalCover(const Aabb& box, Real spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw inputError("spacing: the cover spacing h must be a finite number > 0 (got ", spacing,
                     " m)");
  if (!finite(box.lo) || !finite(box.hi))
    throw inputError("box: the box to cover must be finite (got lo (", box.lo.x(), ", ", box.lo.y(),
                     "), hi (", box.hi.x(), ", ", box.hi.y(), ") m)");
  if (box.hi.x() < box.lo.x() || box.hi.y() < box.lo.y())
    throw inputError("box: hi must not be below lo (got lo (", box.lo.x(), ", ", box.lo.y(),
                     "), hi (", box.hi.x(), ", ", box.hi.y(), ") m)");
  h_ = spacing;
  pitch_ = spacing * std::sqrt(Real(3)) / 2;
  const Real nx = std::ceil((box.hi.x() - box.lo.x()) / h_) + 3;
  const Real ny = std::max(Real(2), std::ceil((box.hi.y() - box.lo.y()) / pitch_) + 1);
  if (nx > kMaxNodesPerDirection || ny > kMaxNodesPerDirection)
    throw inputError("spacing: h = ", spacing, " m is too small for a box of ",
                     box.hi.x() - box.lo.x(), " x ", box.hi.y() - box.lo.y(), " m (more than ",
                     kMaxNodesPerDirection, " nodes per direction)");
  nx_ = static_cast<std::size_t>(nx);
  ny_ = static_cast<std::size_t>(ny);
  origin_ = Vec2(box.lo.x() - h_, box.lo.y());
  // Every strip covers x in [x0 + h/2, x0 + (nx - 1) h] at all heights (its ragged ends stick
  // out by half a triangle on alternate rows).
  covered_ = {Vec2(origin_.x() + h_ / 2, origin_.y()),
              Vec2(origin_.x() + (nx_ - 1) * h_, origin_.y() + (ny_ - 1) * pitch_)};
}

Vec2 MathematicalCover::node(std::size_t n) const {
  const std::size_t i = n % nx_, j = n / nx_;
  const Real shift = (j % 2) ? Real(0.5) : Real(0);
  return Vec2(origin_.x() + (static_cast<Real>(i) + shift) * h_,
              origin_.y() + static_cast<Real>(j) * pitch_);
}

std::array<std::size_t, 3> MathematicalCover::triangle(std::size_t t) const {
  const std::size_t kind = t % 2, cell = t / 2;
  const std::size_t i = cell % (nx_ - 1), j = cell / (nx_ - 1);
  const std::size_t b0 = j * nx_ + i, b1 = b0 + 1;  // row j, columns i and i+1
  const std::size_t t0 = b0 + nx_, t1 = t0 + 1;     // row j+1, columns i and i+1
  if (j % 2 == 0) {                                 // row j unshifted, row j+1 shifted right by h/2
    if (kind == 0) return {b0, b1, t0};
    return {b1, t1, t0};
  }
  // row j shifted right by h/2, row j+1 unshifted
  if (kind == 0) return {b0, b1, t1};
  return {b0, t1, t0};
}

std::array<Vec2, 3> MathematicalCover::triangleVertices(std::size_t t) const {
  const auto n = triangle(t);
  return {node(n[0]), node(n[1]), node(n[2])};
}

std::vector<std::size_t> MathematicalCover::trianglesNear(const Aabb& box) const {
  std::vector<std::size_t> out;
  const Real j0 = std::floor((box.lo.y() - origin_.y()) / pitch_) - 1;
  const Real j1 = std::floor((box.hi.y() - origin_.y()) / pitch_);
  // A triangle of column i spans at most x in [x0 + i h, x0 + (i + 3/2) h].
  const Real i0 = std::floor((box.lo.x() - origin_.x()) / h_) - 2;
  const Real i1 = std::floor((box.hi.x() - origin_.x()) / h_) + 1;
  const Real jmax = static_cast<Real>(ny_ - 2), imax = static_cast<Real>(nx_ - 2);
  if (j1 < 0 || j0 > jmax || i1 < 0 || i0 > imax) return out;
  const auto ja = static_cast<std::size_t>(std::max(Real(0), j0));
  const auto jb = static_cast<std::size_t>(std::min(jmax, j1));
  const auto ia = static_cast<std::size_t>(std::max(Real(0), i0));
  const auto ib = static_cast<std::size_t>(std::min(imax, i1));
  for (std::size_t j = ja; j <= jb; ++j)
    for (std::size_t i = ia; i <= ib; ++i)
      for (std::size_t kind = 0; kind < 2; ++kind) {
        const std::size_t t = 2 * (j * (nx_ - 1) + i) + kind;
        const auto v = triangleVertices(t);
        Aabb tb{v[0].cwiseMin(v[1]).cwiseMin(v[2]), v[0].cwiseMax(v[1]).cwiseMax(v[2])};
        if (tb.overlaps(box)) out.push_back(t);
      }
  return out;
}

std::size_t MathematicalCover::locate(const Vec2& p) const {
  const Aabb near{p, p};
  std::size_t best = npos;
  Real bestMin = -std::numeric_limits<Real>::infinity();
  for (std::size_t t : trianglesNear(near)) {
    const auto v = triangleVertices(t);
    const Real twiceArea = cross(v[1] - v[0], v[2] - v[0]);
    Real minBary = std::numeric_limits<Real>::infinity();
    for (int k = 0; k < 3; ++k)
      minBary =
          std::min(minBary, cross(v[(k + 2) % 3] - v[(k + 1) % 3], p - v[(k + 1) % 3]) / twiceArea);
    if (minBary > bestMin) bestMin = minBary, best = t;
  }
  return bestMin >= -1e-12 ? best : npos;
}

}  // namespace capnmm
