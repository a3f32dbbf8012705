// SPDX-License-Identifier: MIT
#include "skeleton/power_weight_fit.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <limits>

namespace capnmm {

namespace {

struct AreaError {
  Real total = 0;        // sum_i |A_i - T_i| [m^2]
  Real maxRelative = 0;  // max_i |A_i - T_i| / T_i
  Real minArea = 0;      // min_i A_i [m^2]
};

AreaError areaError(const std::vector<PowerCell>& cells, const std::vector<Real>& targets) {
  AreaError e;
  e.minArea = std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Real a = cellArea(cells[i]), d = std::abs(a - targets[i]);
    e.total += d;
    e.maxRelative = std::max(e.maxRelative, d / targets[i]);
    e.minArea = std::min(e.minArea, a);
  }
  return e;
}

// The Newton step dw solving J dw = T - A, J the (graph Laplacian) Jacobian of the cell areas.
Eigen::VectorXd newtonStep(const std::vector<Vec2>& sites, const std::vector<PowerCell>& cells,
                           const std::vector<Real>& targets) {
  const auto n = static_cast<Eigen::Index>(sites.size());
  std::vector<Eigen::Triplet<Real>> entries;
  Eigen::VectorXd rhs(n);
  Real diagonalSum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const PowerCell& cell = cells[static_cast<std::size_t>(i)];
    rhs(i) = targets[static_cast<std::size_t>(i)] - cellArea(cell);
    for (std::size_t k = 0, m = cell.vertices.size(); k < m; ++k) {
      const int j = cell.neighbours[k];
      if (j < 0) continue;
      const Real length = (cell.vertices[(k + 1) % m] - cell.vertices[k]).norm();
      const Real c =
          length /
          (2 * (sites[static_cast<std::size_t>(j)] - sites[static_cast<std::size_t>(i)]).norm());
      entries.emplace_back(i, i, c);
      entries.emplace_back(i, j, -c);
      diagonalSum += c;
    }
  }
  // The Laplacian is singular (adding a constant to all weights changes nothing); a tiny shift
  // of the diagonal picks the step with no mean change.
  const Real shift = 1e-10 * diagonalSum / static_cast<Real>(n);
  for (Eigen::Index i = 0; i < n; ++i) entries.emplace_back(i, i, shift);
  Eigen::SparseMatrix<Real> jacobian(n, n);
  jacobian.setFromTriplets(entries.begin(), entries.end());
  // Symmetrise: each edge was seen from both sides, with lengths equal up to rounding.
  const Eigen::SparseMatrix<Real> symmetric =
      0.5 * (jacobian + Eigen::SparseMatrix<Real>(jacobian.transpose()));
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Real>> solver(symmetric);
  if (solver.info() != Eigen::Success) return Eigen::VectorXd::Zero(n);
  return solver.solve(rhs);
}

}  // namespace

PowerWeightFit fitPowerWeights(const std::vector<Vec2>& sites, const std::vector<Real>& targets,
                               const Aabb& box, std::vector<Real> weights, Real tolerance,
                               int maxIterations) {
  PowerWeightFit fit;
  fit.cells = powerDiagram(sites, weights, box);
  AreaError error = areaError(fit.cells, targets);
  const Real floorArea =
      0.5 * std::min(error.minArea, *std::min_element(targets.begin(), targets.end()));
  while (fit.iterations < maxIterations && error.maxRelative > tolerance) {
    const Eigen::VectorXd step = newtonStep(sites, fit.cells, targets);
    bool accepted = false;
    for (Real alpha = 1; alpha > 1e-6 && !accepted; alpha *= 0.5) {
      std::vector<Real> trial = weights;
      for (std::size_t i = 0; i < trial.size(); ++i)
        trial[i] += alpha * step(static_cast<Eigen::Index>(i));
      std::vector<PowerCell> cells = powerDiagram(sites, trial, box);
      const AreaError e = areaError(cells, targets);
      if (e.minArea >= floorArea && e.total <= (1 - 0.5 * alpha) * error.total) {
        weights.swap(trial), fit.cells.swap(cells), error = e, accepted = true;
      }
    }
    ++fit.iterations;
    if (!accepted) break;
  }
  fit.weights = std::move(weights);
  fit.maxRelativeError = error.maxRelative;
  return fit;
}

}  // namespace capnmm
