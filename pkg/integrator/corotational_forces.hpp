// SPDX-License-Identifier: MIT
// corotational_forces.hpp: the corotational internal force, strain energy and element stresses of
// one grain, summed over its manifold elements. 2D, per unit thickness (1 m), SI.
#pragma once

#include <vector>

#include "cover/cover_assembly.hpp"
#include "integrator/corotational_element.hpp"

namespace capnmm {

/// f_int = sum_e f_e (corotational_element.hpp) on the grain's DOFs for displacements u [m];
/// the resisting force, M a = f_ext - f_int [N/m].
Eigen::VectorXd internalForce(const PhysicalCover& cover, const ElasticMaterial& material,
                              const Eigen::VectorXd& u);

/// Elastic strain energy sum_e A_e/2 sigma_e : eps_e [J/m].
Real elasticEnergy(const PhysicalCover& cover, const ElasticMaterial& material,
                   const Eigen::VectorXd& u);

/// The corotational response of every element, in element order.
std::vector<CorotationalResponse> elementResponses(const PhysicalCover& cover,
                                                   const ElasticMaterial& material,
                                                   const Eigen::VectorXd& u);

/// Largest |stress component| (xx, yy or xy, rotated frame) over the elements [Pa].
Real maxElementStress(const PhysicalCover& cover, const ElasticMaterial& material,
                      const Eigen::VectorXd& u);

}  // namespace capnmm
