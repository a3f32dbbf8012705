// SPDX-License-Identifier: MIT
#include "integrator/corotational_forces.hpp"

namespace capnmm {

Eigen::VectorXd internalForce(const PhysicalCover& cover, const ElasticMaterial& material,
                              const Eigen::VectorXd& u) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cover.dofCount()));
  for (const auto& e : cover.elements()) {
    const ElementVector fe =
        corotationalResponse(e, material, gatherElementDisplacement(e, u)).force;
    const auto dofs = elementDofs(e);
    for (int i = 0; i < 6; ++i) f[dofs[i]] += fe[i];
  }
  return f;
}

Real elasticEnergy(const PhysicalCover& cover, const ElasticMaterial& material,
                   const Eigen::VectorXd& u) {
  Real w = 0;
  for (const auto& e : cover.elements())
    w += corotationalResponse(e, material, gatherElementDisplacement(e, u)).energy;
  return w;
}

std::vector<CorotationalResponse> elementResponses(const PhysicalCover& cover,
                                                   const ElasticMaterial& material,
                                                   const Eigen::VectorXd& u) {
  std::vector<CorotationalResponse> out;
  out.reserve(cover.elements().size());
  for (const auto& e : cover.elements())
    out.push_back(corotationalResponse(e, material, gatherElementDisplacement(e, u)));
  return out;
}

Real maxElementStress(const PhysicalCover& cover, const ElasticMaterial& material,
                      const Eigen::VectorXd& u) {
  Real m = 0;
  for (const auto& e : cover.elements())
    m = std::max(m, corotationalResponse(e, material, gatherElementDisplacement(e, u))
                        .stress.cwiseAbs()
                        .maxCoeff());
  return m;
}

}  // namespace capnmm
