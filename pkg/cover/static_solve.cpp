// SPDX-License-Identifier: MIT
// static_solve.cpp: reduction of K u = f to the free DOFs and its sparse LDL^T solve.
#include "cover/static_solve.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "core/errors.hpp"
#include "cover/cover_assembly.hpp"

namespace capnmm {

namespace {

// Rigid motions u = t + w (-y, x) (scaled by sqrt(area)) vanishing on the fixed DOFs make the
// Gram matrix of their values there singular: its eigenvalues relative to the largest fall to
// round-off (1e-16); two fixed patches a spacing h apart give (h^2 / area), e.g. 1e-6.
constexpr Real kRigidRankRatio = 1e-12;
// Backstop for other mechanisms (pieces joined at a point only): an LDL^T pivot below this
// fraction of its diagonal entry of K_ff. Restrained covers of 10^2..10^4 patches give >= 1e-4;
// a free rigid motion gives round-off between -1e-12 and 1e-10, too close to call, hence the
// rigid-motion check above.
constexpr Real kSingularPivotRatio = 1e-12;

// Throws unless v has n finite entries (or is empty, when `emptyOk`).
void checkVector(const Eigen::VectorXd& v, Eigen::Index n, bool emptyOk, const char* field) {
  if (emptyOk && v.size() == 0) return;
  if (v.size() != n) throw inputError(field, ": ", v.size(), " entries for ", n, " DOFs");
  if (!v.allFinite()) throw inputError(field, ": has non-finite entries");
}

// True if no rigid motion of the grain (2 translations, 1 rotation) vanishes on all fixed DOFs;
// K's null space is these motions, so K_ff is then regular (for a cover joined along edges).
bool fixesRigidMotions(const PhysicalCover& cover, const Eigen::VectorXi& freeIndex) {
  Vec2 centre(0, 0);
  for (const auto& p : cover.patches())
    centre += p.position / static_cast<Real>(cover.patches().size());
  const Real scale = std::sqrt(cover.area());
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  for (Eigen::Index d = 0; d < freeIndex.size(); ++d) {
    if (freeIndex[d] >= 0) continue;
    const Vec2 r = (cover.patches()[static_cast<std::size_t>(d / 2)].position - centre) / scale;
    const Eigen::Vector3d row =
        d % 2 == 0 ? Eigen::Vector3d(1, 0, -r.y()) : Eigen::Vector3d(0, 1, r.x());
    gram += row * row.transpose();
  }
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(gram).eigenvalues();
  return ev[0] > kRigidRankRatio * ev[2];
}

}  // namespace

Eigen::VectorXd solveStatic(const PhysicalCover& cover, const ElasticMaterial& material,
                            const Eigen::VectorXd& force,
                            const std::vector<Eigen::Index>& fixedDofs,
                            const Eigen::VectorXd& prescribed) {
  const auto n = static_cast<Eigen::Index>(cover.dofCount());
  checkVector(force, n, false, "force");
  checkVector(prescribed, n, true, "prescribed");
  Eigen::VectorXd u = prescribed.size() == 0 ? Eigen::VectorXd::Zero(n) : prescribed;

  // Free DOF d has reduced index freeIndex[d] >= 0; fixed DOFs have -1.
  Eigen::VectorXi freeIndex = Eigen::VectorXi::Zero(n);
  for (Eigen::Index d : fixedDofs) {
    if (d < 0 || d >= n)
      throw inputError("fixed_dofs: DOF id ", d, " is out of range [0, ", n, ")");
    freeIndex[d] = -1;
  }
  int freeCount = 0;
  for (Eigen::Index d = 0; d < n; ++d) freeIndex[d] = freeIndex[d] == 0 ? freeCount++ : -1;
  if (freeCount == 0) return u;
  if (!fixesRigidMotions(cover, freeIndex))
    throw inputError("fixed_dofs: the ", fixedDofs.size(), " fixed DOFs leave a rigid-body motion ",
                     "of the grain free (singular stiffness on the ", freeCount, " free DOFs)");

  // K_ff u_f = f_f - K_fc u_c.
  const SparseMatrix K = assembleStiffness(cover, material);
  std::vector<Eigen::Triplet<Real>> entries;
  entries.reserve(static_cast<std::size_t>(K.nonZeros()));
  Eigen::VectorXd rhs(freeCount);
  for (Eigen::Index d = 0; d < n; ++d)
    if (freeIndex[d] >= 0) rhs[freeIndex[d]] = force[d];
  for (Eigen::Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) {
      const int fi = freeIndex[it.row()], fj = freeIndex[j];
      if (fi >= 0 && fj >= 0) entries.emplace_back(fi, fj, it.value());
      if (fi >= 0 && fj < 0) rhs[fi] -= it.value() * u[j];
    }
  SparseMatrix Kff(freeCount, freeCount);
  Kff.setFromTriplets(entries.begin(), entries.end());

  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(Kff);
  // Pivots against the diagonal of the permuted K_ff, P K_ff P^T, whose diagonal is P diag(K_ff).
  const Eigen::VectorXd diagonal = ldlt.permutationP() * Eigen::VectorXd(Kff.diagonal());
  const Eigen::VectorXd pivots = ldlt.vectorD();
  Real worst = 1;
  for (int i = 0; i < freeCount; ++i) worst = std::min(worst, pivots[i] / diagonal[i]);
  if (ldlt.info() != Eigen::Success || !(worst > kSingularPivotRatio))
    throw inputError("fixed_dofs: the stiffness on the ", freeCount,
                     " free DOFs is singular (a mechanism; smallest pivot / diagonal ", worst, ")");
  const Eigen::VectorXd uf = ldlt.solve(rhs);
  for (Eigen::Index d = 0; d < n; ++d)
    if (freeIndex[d] >= 0) u[d] = uf[freeIndex[d]];
  return u;
}

}  // namespace capnmm
