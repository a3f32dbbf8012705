// SPDX-License-Identifier: MIT
// test_cantilever_convergence.cpp: a slender elastic grain clamped at one end and sheared at the
// other (plane strain) converges to the Timoshenko beam deflection as the cover is refined;
// solveStatic's support and input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cover/cover_assembly.hpp"
#include "cover/static_solve.hpp"
#include "cover_fixtures.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

/// BeamTheory: the two parts of the Timoshenko tip deflection.
struct BeamTheory {
  Real bending, shear;  ///< v_b(L), v_s(L) [m]
  Real deflection() const { return bending + shear; }
};

// Reference: Timoshenko beam of length L, depth H, unit thickness, tip shear P [N/m]. Bending:
// M(x) = P (L - x), v'' = M / (E' I), v(0) = v'(0) = 0 give v_b(L) = P L^3 / (3 E' I),
// I = H^3 / 12 [m^3]. Shear: the shear force P makes a uniform shear angle P / (k G A), A = H,
// shear coefficient k = 5/6 (rectangle), G = E / (2 (1 + nu)); v_s(L) = P L / (k G A).
// Plane strain: eps_zz = 0 and, in a slender beam, sig_yy ~ 0, so sig_xx = E' eps_xx with
// E' = E / (1 - nu^2); G is the same as in 3D. Beam L x H [m], tip shear P [N/m].
BeamTheory timoshenko(const ElasticMaterial& m, Real L, Real H, Real P) {
  const Real nu = m.poissonRatio(), Ep = m.youngModulus() / (1 - nu * nu);
  return {P * L * L * L / (3 * Ep * H * H * H / 12), P * L / (5.0 / 6.0 * m.shearModulus() * H)};
}

// The rectangle with corners 0, L e1, L e1 + H e2, H e2 [m], e2 = perpLeft(e1).
ConvexPolygon beamGrain(Real L, Real H, const Vec2& e1) {
  const Vec2 along = L * e1, across = H * perpLeft(e1);
  return ConvexPolygon({Vec2(0, 0), along, along + across, across}, "cantilever");
}

// The beam [0, L] x [0, H] in local axes (x along e1, y along e2) from corner c0 = (0, 0).
// Clamp: NMM patch values are not point values on the boundary; fixing every patch whose node
// lies at or beyond the clamped edge (x <= 0; the patches whose star crosses the edge) makes
// u = 0 exactly on it only if the edge lies on a mesh line, where only the weights of nodes on
// that line are nonzero. Off a mesh line the fixed nodes at -h < x < 0 clamp a virtual
// extension, the beam acts O(h) longer and converges at first order. So the clamped edge lies
// on the 60 degree mesh line through the node (0, 0) and the axis e1 points at -30 degrees,
// no mesh direction: the long sides and the loaded end cut triangles at arbitrary places.
/// Cantilever: the beam's size, load, axes and grain.
struct Cantilever {
  Real H = kR, L = 10 * kR;    ///< depth, length [m]
  Real P = 1e-2;               ///< end shear resultant [N/m]
  Vec2 e1 = unitAt(-kPi / 6);  ///< beam axis
  Vec2 e2 = perpLeft(e1);      ///< transverse axis, along the clamped edge
  ConvexPolygon grain = beamGrain(L, H, e1);
};

// The mesh box: node (0, 0) for every h = H / 2^k (k >= 1): lo.x = -H, lo.y a whole number of
// row pitches H sqrt(3)/2 below 0.
Aabb meshBox(const Cantilever& c) {
  const Real pitch = c.H * std::sqrt(3.0) / 2;
  return {Vec2(-c.H, -std::ceil(-c.grain.aabb().lo.y() / pitch) * pitch), c.grain.aabb().hi};
}

// Both DOFs of every patch whose node lies at or beyond the clamped edge (x <= 0).
std::vector<Eigen::Index> clampDofs(const Cantilever& c, const PhysicalCover& pc) {
  const Real tol = 1e-9 * pc.mathematicalCover().spacing();
  std::vector<Eigen::Index> fixed;
  for (std::size_t p = 0; p < pc.patches().size(); ++p)
    if (pc.patches()[p].position.dot(c.e1) <= tol)
      for (std::size_t d : {2 * p, 2 * p + 1}) fixed.push_back(static_cast<Eigen::Index>(d));
  return fixed;
}

/// CantileverSolution: cover counts, clamp and cut sizes and end deflection on one mesh.
struct CantileverSolution {
  CoverCounts counts;
  std::size_t fixedPatches = 0, cutElements = 0;
  Real deflection = 0;   ///< mean end deflection along e2 [m]
  Real sampledMean = 0;  ///< the same from u at 64 points of the end [m]
};

// Solves the cantilever on a cover of spacing h [m]. The end load is the uniform traction
// P / H e2, whose consistent nodal force f gives f^T u = P (mean of u . e2 over the end): the
// mean end deflection is f^T u / P, exact for the piecewise-linear u.
CantileverSolution solveCantilever(const Cantilever& c, Real h) {
  const PhysicalCover pc(MathematicalCover(meshBox(c), h), c.grain);
  const Vec2 a = c.L * c.e1, b = a + c.H * c.e2;  // the loaded end
  const Eigen::VectorXd f = assembleBoundaryTraction(pc, a, b, (c.P / c.H) * c.e2);
  const std::vector<Eigen::Index> fixed = clampDofs(c, pc);
  const Eigen::VectorXd u = solveStatic(pc, quartz(), f, fixed);
  CantileverSolution s;
  s.counts = pc.counts();
  s.fixedPatches = fixed.size() / 2;
  for (const auto& e : pc.elements())
    if (e.area() < (1 - 1e-9) * e.weights().triangleArea()) ++s.cutElements;
  s.deflection = f.dot(u) / c.P;
  const int n = 64;
  for (int i = 0; i < n; ++i)
    s.sampledMean += pc.displacementAt(u, a + (i + 0.5) / n * (b - a)).dot(c.e2) / n;
  return s;
}

// Mesh h = H/2, H/4, H/8, H/16 (nested: each triangle splits into four). Theory checked:
// * the NMM space of a convex grain is that of the continuous piecewise-linear functions on the
//   mesh, nested under refinement, and the clamp is exact, so the compliance f^T u / P is the
//   Galerkin lower bound of the 2D one and increases strictly;
// * linear weights: the energy-norm error is O(h), the compliance error its square, O(h^2); so
//   the error against the beam falls, at order log2(e_h / e_h/2) > 1 on the last refinement
//   (near 2 while the discretisation error dominates the beam model's own);
// * Aitken's extrapolation of the three finest deflections (no assumed order) is the 2D
//   solution; beam theory differs from it by end effects of the size of the shear term
//   (restrained warping and Poisson contraction at the clamp, uniform instead of parabolic end
//   shear), so it must lie within s = v_s / (v_b + v_s) of the reference (0.8 % here);
// * the finest error is below 2 s: s for the beam model, s for the discretisation. This is four
//   times below the 6.25 % shift that E instead of E' would make.
TEST(CantileverConvergence, EndDeflectionConvergesToTheTimoshenkoBeam) {
  const Cantilever c;
  const BeamTheory beam = timoshenko(quartz(), c.L, c.H, c.P);
  const Real ref = beam.deflection(), s = beam.shear / ref;
  std::vector<Real> deflection, error;
  std::printf("%6s %8s %8s %5s %12s %12s %9s %6s\n", "h", "patches", "elements", "cut", "delta [m]",
              "delta_ref [m]", "error", "order");
  for (int k : {2, 4, 8, 16}) {
    const Real h = c.H / k;
    const CantileverSolution sol = solveCantilever(c, h);
    EXPECT_EQ(sol.fixedPatches, static_cast<std::size_t>(k + 1)) << "clamped edge off mesh line";
    EXPECT_GE(sol.cutElements, static_cast<std::size_t>(c.L / h)) << "grain aligned with mesh";
    EXPECT_NEAR(sol.sampledMean, sol.deflection, 1e-3 * sol.deflection);
    deflection.push_back(sol.deflection);
    error.push_back(std::abs(sol.deflection / ref - 1));
    const std::size_t i = error.size() - 1;
    const Real order = i > 0 ? std::log2(error[i - 1] / error[i]) : std::nan("");
    std::printf("%6s %8zu %8zu %5zu %12.5e %12.5e %9.5f %6.2f\n",
                ("H/" + std::to_string(k)).c_str(), sol.counts.physicalPatches,
                sol.counts.manifoldElements, sol.cutElements, sol.deflection, ref, error[i], order);
  }
  const std::size_t n = deflection.size();
  for (std::size_t i = 1; i < n; ++i) {
    EXPECT_GT(deflection[i], deflection[i - 1]) << "compliance must grow under refinement";
    EXPECT_LT(error[i], error[i - 1]) << "error must fall under refinement";
  }
  EXPECT_GT(std::log2(error[n - 2] / error[n - 1]), 1.0);
  const Real d1 = deflection[n - 2] - deflection[n - 3], d2 = deflection[n - 1] - deflection[n - 2];
  EXPECT_GT(d1 / d2, 2.0) << "self-convergence order must exceed 1";
  const Real extrapolated = deflection[n - 1] + d2 * d2 / (d1 - d2);
  std::printf("shear share s = %.5f, Aitken extrapolation %.5e (error %.5f)\n", s, extrapolated,
              std::abs(extrapolated / ref - 1));
  EXPECT_LT(std::abs(extrapolated / ref - 1), s);
  EXPECT_LT(error[n - 1], 2 * s);
}

// A small clamped cover for the solver checks (h = H/2).
PhysicalCover smallCantilever(const Cantilever& c) {
  return PhysicalCover(MathematicalCover(meshBox(c), c.H / 2), c.grain);
}

// A rigid motion prescribed on the clamp, no load: K annihilates rigid motions, so the unique
// solution is that motion on every patch.
TEST(CantileverStaticSolve, PrescribedRigidMotionIsReproducedEverywhere) {
  const Cantilever c;
  const PhysicalCover pc = smallCantilever(c);
  // Translation [m] plus a rotation of 1e-4 rad about the origin.
  const auto rigid = [](const Vec2& x) -> Vec2 { return Vec2(3e-9, -1e-9) + 1e-4 * perpLeft(x); };
  const Eigen::VectorXd expected = pc.patchValuesOf(rigid);
  const Eigen::VectorXd u =
      solveStatic(pc, quartz(), Eigen::VectorXd::Zero(pc.dofCount()), clampDofs(c, pc), expected);
  EXPECT_LE((u - expected).lpNorm<Eigen::Infinity>(), 1e-10 * expected.lpNorm<Eigen::Infinity>());
}

TEST(CantileverStaticSolve, BadSupportsAndSizesAreRejected) {
  const Cantilever c;
  const PhysicalCover pc = smallCantilever(c);
  const auto n = static_cast<Eigen::Index>(pc.dofCount());
  const Eigen::VectorXd f = Eigen::VectorXd::Ones(n);
  const ElasticMaterial m = quartz();
  const std::vector<Eigen::Index> twoPatches{0, 1, n - 2, n - 1};  // fixes every rigid motion
  expectInputError([&] { solveStatic(pc, m, f, {0, 1, 2, n}); }, "fixed_dofs");
  expectInputError([&] { solveStatic(pc, m, f, {-1, 0, 1}); }, "fixed_dofs");
  expectInputError([&] { solveStatic(pc, m, f, {}); }, "fixed_dofs");         // floating
  expectInputError([&] { solveStatic(pc, m, f, {0, 1}); }, "fixed_dofs");     // rotation free
  expectInputError([&] { solveStatic(pc, m, f, {0, 2, 4}); }, "fixed_dofs");  // y free
  expectInputError([&] { solveStatic(pc, m, Eigen::VectorXd::Ones(n - 1), twoPatches); }, "force");
  expectInputError([&] { solveStatic(pc, m, f, twoPatches, Eigen::VectorXd::Zero(2)); },
                   "prescribed");
  Eigen::VectorXd bad = f;
  bad[3] = std::nan("");
  expectInputError([&] { solveStatic(pc, m, bad, twoPatches); }, "force");
  EXPECT_NO_THROW(solveStatic(pc, m, f, twoPatches));
}

}  // namespace
}  // namespace capnmm
