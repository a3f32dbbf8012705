// SPDX-License-Identifier: MIT
#include "dynamics/point_weights.hpp"

#include <stdexcept>

namespace capnmm {

PointWeights pointWeights(const PhysicalCover& cover, const Vec2& X) {
  const std::size_t e = cover.elementAt(X);
  if (e == PhysicalCover::npos) throw std::out_of_range("pointWeights: point outside the grain");
  const ManifoldElement& el = cover.elements()[e];
  PointWeights pw;
  pw.patches = el.patches();
  pw.weights = el.weights().values(X);
  return pw;
}

Vec2 displacementAt(const PointWeights& pw, const Eigen::VectorXd& u) {
  Vec2 out(0, 0);
  for (int k = 0; k < 3; ++k) {
    const auto q = static_cast<Eigen::Index>(pw.patches[k]);
    out += pw.weights[k] * Vec2(u[2 * q], u[2 * q + 1]);
  }
  return out;
}

void addPointForce(const PointWeights& pw, const Vec2& F, Eigen::VectorXd& f) {
  for (int k = 0; k < 3; ++k) {
    const auto q = static_cast<Eigen::Index>(pw.patches[k]);
    f[2 * q] += pw.weights[k] * F.x();
    f[2 * q + 1] += pw.weights[k] * F.y();
  }
}

void addPointForce(const PhysicalCover& cover, const Vec2& X, const Vec2& F, Eigen::VectorXd& f) {
  addPointForce(pointWeights(cover, X), F, f);
}

}  // namespace capnmm
