// SPDX-License-Identifier: MIT
#include "integrator/critical_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cover/cover_assembly.hpp"

namespace capnmm {

Eigen::VectorXd stiffnessRowSums(const PhysicalCover& cover, const ElasticMaterial& material) {
  Eigen::VectorXd rowSums = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cover.dofCount()));
  for (const auto& e : cover.elements()) {
    const ElementMatrix Ke = elementStiffness(e, material);
    const auto dofs = elementDofs(e);
    for (int i = 0; i < 6; ++i) rowSums[dofs[i]] += Ke.row(i).cwiseAbs().sum();
  }
  return rowSums;
}

Real maxFrequencyBound(const PhysicalCover& cover, const ElasticMaterial& material) {
  const Eigen::VectorXd rowSums = stiffnessRowSums(cover, material);
  const Eigen::VectorXd m = assembleLumpedMass(cover, material);
  Real w2 = 0;
  for (Eigen::Index i = 0; i < rowSums.size(); ++i)
    if (m[i] > 0) w2 = std::max(w2, rowSums[i] / m[i]);
  return std::sqrt(w2);
}

Real criticalTimeStep(const PhysicalCover& cover, const ElasticMaterial& material) {
  const Real w = maxFrequencyBound(cover, material);
  return w > 0 ? 2 / w : std::numeric_limits<Real>::infinity();
}

Real pWaveSpeed(const ElasticMaterial& material) {
  return std::sqrt(material.elasticity()(0, 0) / material.density());
}

Real altitudeTimeStep(const PhysicalCover& cover, const ElasticMaterial& material) {
  Real hMin = std::numeric_limits<Real>::infinity();
  for (const auto& e : cover.elements()) {
    const auto& w = e.weights();
    for (int k = 0; k < 3; ++k)  // altitude from vertex k = 1 / |grad w_k|
      hMin = std::min(hMin, 1 / w.gradient(k).norm());
  }
  return hMin / pWaveSpeed(material);
}

}  // namespace capnmm
