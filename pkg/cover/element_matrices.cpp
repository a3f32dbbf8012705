// SPDX-License-Identifier: MIT
#include "cover/element_matrices.hpp"

namespace capnmm {

StrainMatrix strainDisplacementMatrix(const ManifoldElement& e) {
  StrainMatrix B = StrainMatrix::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vec2& g = e.weights().gradient(k);
    B(0, 2 * k) = g.x();
    B(1, 2 * k + 1) = g.y();
    B(2, 2 * k) = g.y();
    B(2, 2 * k + 1) = g.x();
  }
  return B;
}

ElementMatrix elementStiffness(const ManifoldElement& e, const ElasticMaterial& material) {
  const StrainMatrix B = strainDisplacementMatrix(e);
  ElementMatrix K = e.area() * B.transpose() * material.elasticity() * B;
  return 0.5 * (K + K.transpose());  // exactly symmetric
}

WeightMatrix consistentMass(const ManifoldElement& e, const ElasticMaterial& material) {
  const auto wc = e.weights().values(e.centroid());
  WeightMatrix M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      M(i, j) = material.density() *
                (e.area() * wc[i] * wc[j] +
                 e.weights().gradient(i).dot(e.secondMoment() * e.weights().gradient(j)));
  return M;
}

Eigen::Matrix<Real, 3, 1> lumpedMass(const ManifoldElement& e, const ElasticMaterial& material) {
  return material.density() * e.area() * e.weights().values(e.centroid());
}

ElementVector bodyForceVector(const ManifoldElement& e, const Vec2& bodyForce) {
  const auto wc = e.weights().values(e.centroid());
  ElementVector f;
  for (int k = 0; k < 3; ++k) f.segment<2>(2 * k) = e.area() * wc[k] * bodyForce;
  return f;
}

ElementVector edgeTractionVector(const ManifoldElement& e, const Vec2& a, const Vec2& b,
                                 const Vec2& traction) {
  const auto wm = e.weights().values(0.5 * (a + b));
  const Real length = (b - a).norm();
  ElementVector f;
  for (int k = 0; k < 3; ++k) f.segment<2>(2 * k) = length * wm[k] * traction;
  return f;
}

Voigt elementStrain(const ManifoldElement& e, const ElementVector& ue) {
  return strainDisplacementMatrix(e) * ue;
}

Voigt elementStress(const ManifoldElement& e, const ElasticMaterial& material,
                    const ElementVector& ue) {
  return material.elasticity() * elementStrain(e, ue);
}

}  // namespace capnmm
