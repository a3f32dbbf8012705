// SPDX-License-Identifier: MIT
// static_solve.hpp: the linear static problem K u = f of one grain's cover with prescribed DOFs
// (supports), solved by sparse LDL^T on the free DOFs. 2D, per unit thickness, SI.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cover/elastic_material.hpp"
#include "cover/physical_cover.hpp"

namespace capnmm {

/// Displacements u [m] (dofCount() entries) solving K u = f on the free DOFs, with u = prescribed
/// on `fixedDofs` (ids 2p / 2p+1 of patch p; repeats allowed). `force` [N/m] has dofCount()
/// entries; its entries on fixed DOFs are ignored (they take the support reactions).
/// `prescribed` [m]: empty for u = 0 on the fixed DOFs, else dofCount() entries of which those
/// on fixed DOFs are used. Throws InputError naming `force`, `prescribed` or `fixed_dofs` for a
/// wrong size, non-finite values, an id out of [0, dofCount()), or supports that leave a
/// rigid-body motion or another mechanism free (singular stiffness on the free DOFs).
Eigen::VectorXd solveStatic(const PhysicalCover& cover, const ElasticMaterial& material,
                            const Eigen::VectorXd& force,
                            const std::vector<Eigen::Index>& fixedDofs,
                            const Eigen::VectorXd& prescribed = Eigen::VectorXd());

}  // namespace capnmm
