// SPDX-License-Identifier: MIT
// corotational_element.hpp: the large-rotation (corotational) response of one manifold element
// with linear weights: deformation gradient, polar decomposition, small strain in the rotated
// frame, stress, internal force and strain energy. 2D, per unit thickness (1 m), SI.
//
// Derivation. The element's weights are the triangle's linear shape functions w_k with constant
// gradients g_k, and sum_k w_k(X) X_k = X, so the current position x(X) = X + sum_k w_k u_k
// has the constant gradient F = I + sum_k u_k g_k^T. Polar decomposition F = R U gives the
// rotation-free Biot strain eps = U - I (= B u~ for the unrotated patch displacements
// u~_k = R^T (X_k + u_k) - X_k, since R^T F = U), sigma = D eps, and the strain energy
// W = A/2 sigma : eps. For an isotropic D, sigma is coaxial with U, so U sigma is symmetric and
// the variation of R drops out of dW: dW = A sigma : (R^T dF) = A (R sigma) : dF. The exact
// internal force is therefore f_k = dW/du_k = A (R sigma) g_k = R (K_e u~)_k, i.e. the element
// stiffness of the reference configuration applied to the unrotated displacement and rotated
// back; the forces are conservative, a rigid motion (F = R) gives eps = 0 and f = 0.
#pragma once

#include "cover/element_matrices.hpp"
#include "integrator/polar_decomposition.hpp"

namespace capnmm {

/// CorotationalResponse: the state of one element at the current displacement (constant on it).
struct CorotationalResponse {
  Mat2 F = Mat2::Identity();     ///< deformation gradient [-]
  Real rotation = 0;             ///< angle of R [rad]
  Voigt strain = Voigt::Zero();  ///< U - I in the rotated frame (engineering shear) [-]
  Voigt stress = Voigt::Zero();  ///< D strain, rotated frame (Biot stress) [Pa]
  ElementVector force = ElementVector::Zero();  ///< internal force on the 3 patches [N/m]
  Real energy = 0;                              ///< A/2 stress . strain [J/m]
};

/// F = I + sum_k u_k g_k^T for the element's six patch displacements ue [m].
Mat2 deformationGradient(const ManifoldElement& e, const ElementVector& ue);

/// Corotational strain, stress, internal force f_k = A R sigma g_k and energy of element e under
/// displacements ue [m]. Requires an isotropic material (ElasticMaterial is).
CorotationalResponse corotationalResponse(const ManifoldElement& e, const ElasticMaterial& material,
                                          const ElementVector& ue);

/// corotationalResponse(e, material, ue).force from e's three weight gradients and area alone
/// (the same arithmetic), for callers that keep these per element.
ElementVector corotationalForce(const Vec2* gradients, Real area, const ElasticMaterial& material,
                                const ElementVector& ue);

/// The stress in the current (global) frame, R sigma R^T, as Voigt (xx, yy, xy) [Pa].
Voigt stressInGlobalFrame(const CorotationalResponse& r);

}  // namespace capnmm
