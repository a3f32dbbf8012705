// SPDX-License-Identifier: MIT
// cover_assembly.hpp: assembly of one grain's element matrices onto its patch DOFs (patch p:
// DOFs 2p, 2p+1): stiffness, lumped mass, body force, boundary traction. 2D, per unit
// thickness, SI.
#pragma once

#include <Eigen/Sparse>
#include <array>

#include "cover/element_matrices.hpp"
#include "cover/physical_cover.hpp"

namespace capnmm {

using SparseMatrix = Eigen::SparseMatrix<Real>;

/// Global DOF ids of an element's six local DOFs (x0, y0, x1, y1, x2, y2).
std::array<Eigen::Index, 6> elementDofs(const ManifoldElement& e);

/// The element's six local displacements taken from the grain's DOF vector u [m].
ElementVector gatherElementDisplacement(const ManifoldElement& e, const Eigen::VectorXd& u);

/// K = sum_e K_e [N/m per m thickness], symmetric, dofCount() square.
SparseMatrix assembleStiffness(const PhysicalCover& cover, const ElasticMaterial& material);

/// Lumped (row-sum) mass per DOF [kg/m]; x and y entries of a patch are equal.
Eigen::VectorXd assembleLumpedMass(const PhysicalCover& cover, const ElasticMaterial& material);

/// Nodal forces of a uniform body force b [N/m^3] (e.g. rho g) [N/m].
Eigen::VectorXd assembleBodyForce(const PhysicalCover& cover, const Vec2& bodyForce);

/// Nodal forces of a uniform traction t [Pa] on the segment [a, b] [m] of the grain's boundary:
/// every element edge lying on that segment (within 1e-10 h) takes its share [N/m].
Eigen::VectorXd assembleBoundaryTraction(const PhysicalCover& cover, const Vec2& a, const Vec2& b,
                                         const Vec2& traction);

}  // namespace capnmm
