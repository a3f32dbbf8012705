// SPDX-License-Identifier: MIT
#include "cover/cover_assembly.hpp"

#include <algorithm>
#include <vector>

namespace capnmm {

namespace {

Eigen::Index dofs(const PhysicalCover& cover) {
  return static_cast<Eigen::Index>(cover.dofCount());
}

void scatter(const ManifoldElement& e, const ElementVector& fe, Eigen::VectorXd& f) {
  const auto d = elementDofs(e);
  for (int i = 0; i < 6; ++i) f[d[i]] += fe[i];
}

}  // namespace

std::array<Eigen::Index, 6> elementDofs(const ManifoldElement& e) {
  std::array<Eigen::Index, 6> d;
  for (int k = 0; k < 3; ++k) {
    d[2 * k] = static_cast<Eigen::Index>(2 * e.patches()[k]);
    d[2 * k + 1] = d[2 * k] + 1;
  }
  return d;
}

ElementVector gatherElementDisplacement(const ManifoldElement& e, const Eigen::VectorXd& u) {
  const auto d = elementDofs(e);
  ElementVector ue;
  for (int i = 0; i < 6; ++i) ue[i] = u[d[i]];
  return ue;
}

SparseMatrix assembleStiffness(const PhysicalCover& cover, const ElasticMaterial& material) {
  std::vector<Eigen::Triplet<Real>> entries;
  entries.reserve(36 * cover.elements().size());
  for (const auto& e : cover.elements()) {
    const ElementMatrix Ke = elementStiffness(e, material);
    const auto d = elementDofs(e);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) entries.emplace_back(d[i], d[j], Ke(i, j));
  }
  SparseMatrix K(dofs(cover), dofs(cover));
  K.setFromTriplets(entries.begin(), entries.end());  // sums duplicates
  return K;
}

Eigen::VectorXd assembleLumpedMass(const PhysicalCover& cover, const ElasticMaterial& material) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(dofs(cover));
  for (const auto& e : cover.elements()) {
    const auto me = lumpedMass(e, material);
    for (int k = 0; k < 3; ++k) {
      const auto p = static_cast<Eigen::Index>(e.patches()[k]);
      m[2 * p] += me[k];
      m[2 * p + 1] += me[k];
    }
  }
  return m;
}

Eigen::VectorXd assembleBodyForce(const PhysicalCover& cover, const Vec2& bodyForce) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs(cover));
  for (const auto& e : cover.elements()) scatter(e, bodyForceVector(e, bodyForce), f);
  return f;
}

Eigen::VectorXd assembleBoundaryTraction(const PhysicalCover& cover, const Vec2& a, const Vec2& b,
                                         const Vec2& traction) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs(cover));
  const Vec2 d = b - a;
  const Real len2 = d.squaredNorm();
  if (!(len2 > 0)) return f;
  const Real tol = 1e-10 * cover.mathematicalCover().spacing();
  const auto onLine = [&](const Vec2& p) { return std::abs(cross(d, p - a)) <= tol * d.norm(); };
  for (const auto& e : cover.elements()) {
    const auto& poly = e.polygon();
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
      const Vec2 &p = poly[i], &q = poly[(i + 1) % n];
      if (!onLine(p) || !onLine(q)) continue;
      // Overlap of the element edge with [a, b], as parameters along a -> b.
      const Real tp = (p - a).dot(d) / len2, tq = (q - a).dot(d) / len2;
      const Real lo = std::max(Real(0), std::min(tp, tq));
      const Real hi = std::min(Real(1), std::max(tp, tq));
      if ((hi - lo) * std::sqrt(len2) <= tol) continue;
      scatter(e, edgeTractionVector(e, a + lo * d, a + hi * d, traction), f);
    }
  }
  return f;
}

}  // namespace capnmm
