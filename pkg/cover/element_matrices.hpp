// SPDX-License-Identifier: MIT
// element_matrices.hpp: the exact element-level mechanics of a manifold element with linear
// weights: B, stiffness, consistent and lumped mass, body-force and edge-traction vectors,
// strain and stress. 2D, per unit thickness (1 m), SI. Local DOF order (x0, y0, x1, y1, x2, y2),
// k = the element's weight / patch k.
#pragma once

#include "cover/elastic_material.hpp"
#include "cover/manifold_element.hpp"

namespace capnmm {

using StrainMatrix = Eigen::Matrix<Real, 3, 6>;   ///< B: eps = B u_e [1/m]
using ElementMatrix = Eigen::Matrix<Real, 6, 6>;  ///< on the element's 6 DOFs
using ElementVector = Eigen::Matrix<Real, 6, 1>;  ///< on the element's 6 DOFs
using WeightMatrix = Eigen::Matrix<Real, 3, 3>;   ///< on the element's 3 weights

/// B = [B_0 B_1 B_2], B_k = [[dw_k/dx, 0], [0, dw_k/dy], [dw_k/dy, dw_k/dx]], constant [1/m].
StrainMatrix strainDisplacementMatrix(const ManifoldElement& e);

/// K_e = integral of B^T D B dA = A B^T D B [N/m per m thickness, i.e. Pa].
ElementMatrix elementStiffness(const ManifoldElement& e, const ElasticMaterial& material);

/// M_ij = rho integral of w_i w_j dA = rho (A w_i(c) w_j(c) + g_i^T J g_j) [kg/m]; the same for
/// x and y. c: centroid, J: central second moment, g: weight gradients (exact for linear w).
WeightMatrix consistentMass(const ManifoldElement& e, const ElasticMaterial& material);

/// Row sums of consistentMass: m_i = rho integral of w_i dA = rho A w_i(c) [kg/m].
Eigen::Matrix<Real, 3, 1> lumpedMass(const ManifoldElement& e, const ElasticMaterial& material);

/// f_k = integral of w_k b dA = A w_k(c) b for a uniform body force b [N/m^3] (e.g. rho g);
/// result [N/m].
ElementVector bodyForceVector(const ManifoldElement& e, const Vec2& bodyForce);

/// f_k = integral over the segment [a, b] of w_k t ds = |b - a| w_k((a + b)/2) t for a uniform
/// traction t [Pa] on a straight piece [a, b] [m] of the element's boundary; result [N/m].
ElementVector edgeTractionVector(const ManifoldElement& e, const Vec2& a, const Vec2& b,
                                 const Vec2& traction);

/// eps = B u_e (Voigt, engineering shear) for element displacements u_e [m].
Voigt elementStrain(const ManifoldElement& e, const ElementVector& ue);

/// sigma = D B u_e [Pa].
Voigt elementStress(const ManifoldElement& e, const ElasticMaterial& material,
                    const ElementVector& ue);

}  // namespace capnmm
