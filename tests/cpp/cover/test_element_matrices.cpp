// SPDX-License-Identifier: MIT
// test_element_matrices.cpp: element-level mechanics of one deformable grain: the patch test,
// rigid-body modes and definiteness of the stiffness, mass and load totals, uniaxial compression
// against plane-strain / plane-stress theory, and material validation.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "cover/cover_assembly.hpp"
#include "cover_fixtures.hpp"

namespace capnmm {
namespace {

using namespace cover_test;

using Mat2d = Eigen::Matrix<Real, 2, 2>;

std::vector<ConvexPolygon> testGrains() {
  std::mt19937 rng(99);
  return {square(0.13 * kR, -0.21 * kR, 2 * kR),
          regularPolygon(Vec2(0.3 * kR, 0.1 * kR), kR, 6, 0.2),
          randomConvexPolygon(rng, Vec2(-0.4 * kR, 0.7 * kR), kR, 11)};
}

Voigt voigtStrain(const Mat2d& G) { return Voigt(G(0, 0), G(1, 1), G(0, 1) + G(1, 0)); }

TEST(ElementMechanics, PatchTestReproducesLinearFieldsAndUniformStressExactly) {
  std::mt19937 rng(5);
  const Vec2 a(3e-8, -2e-8);  // [m]
  Mat2d G;
  G << 1.3e-3, -0.4e-3, 0.7e-3, -2.1e-3;  // displacement gradient [-]
  const auto field = [&](const Vec2& x) -> Vec2 { return a + G * x; };
  for (PlaneModel model : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress}) {
    const ElasticMaterial mat = quartz(model);
    const Voigt eps = voigtStrain(G);
    const Voigt sig = mat.elasticity() * eps;
    for (const auto& grain : testGrains()) {
      const PhysicalCover pc(coverFor(grain, 0.29 * kR), grain);
      ASSERT_GT(pc.elements().size(), 20u);
      const Eigen::VectorXd u = pc.patchValuesOf(field);
      const Real uScale = a.norm() + G.norm() * 2 * kR;
      for (int i = 0; i < 200; ++i) {
        const Vec2 p = randomPointIn(rng, grain);
        EXPECT_LE((pc.displacementAt(u, p) - field(p)).norm(), 1e-10 * uScale);
      }
      for (const auto& e : pc.elements()) {
        const ElementVector ue = gatherElementDisplacement(e, u);
        EXPECT_LE((elementStrain(e, ue) - eps).norm(), 1e-10 * eps.norm());
        EXPECT_LE((elementStress(e, mat, ue) - sig).norm(), 1e-10 * sig.norm());
      }
    }
  }
}

TEST(ElementMechanics, StiffnessAnnihilatesRigidBodyMotions) {
  const ElasticMaterial mat = quartz();
  for (const auto& grain : testGrains()) {
    const PhysicalCover pc(coverFor(grain, 0.31 * kR), grain);
    const Eigen::MatrixXd K(assembleStiffness(pc, mat));
    const Vec2 c = grain.centroid();
    const Eigen::VectorXd tx = pc.patchValuesOf([](const Vec2&) { return Vec2(1e-6, 0); });
    const Eigen::VectorXd ty = pc.patchValuesOf([](const Vec2&) { return Vec2(0, 1e-6); });
    const Eigen::VectorXd rot =  // infinitesimal rotation 1e-3 rad about the centroid
        pc.patchValuesOf([&](const Vec2& x) { return Vec2(1e-3 * perpLeft(x - c)); });
    for (const Eigen::VectorXd* v : {&tx, &ty, &rot})
      EXPECT_LE((K * *v).norm(), 1e-9 * K.norm() * v->norm());
  }
}

TEST(ElementMechanics, StiffnessIsSymmetricPositiveSemidefiniteWithThreeRigidModes) {
  const ElasticMaterial mat = quartz();
  for (const auto& grain : testGrains()) {
    const PhysicalCover pc(coverFor(grain, 0.43 * kR), grain);
    ASSERT_GT(pc.elements().size(), 10u);
    const Eigen::MatrixXd K(assembleStiffness(pc, mat));
    EXPECT_LE((K - K.transpose()).norm(), 1e-14 * K.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
    ASSERT_EQ(eig.info(), Eigen::Success);
    const auto& lambda = eig.eigenvalues();  // ascending
    const Real tol = 1e-9 * lambda.maxCoeff();
    EXPECT_GE(lambda[0], -tol);
    int zeros = 0;
    for (Eigen::Index i = 0; i < lambda.size(); ++i) zeros += std::abs(lambda[i]) <= tol;
    EXPECT_EQ(zeros, 3) << "smallest: " << lambda.head(5).transpose() / lambda.maxCoeff();
  }
}

TEST(ElementMechanics, TotalLumpedMassEqualsDensityTimesArea) {
  const ElasticMaterial mat = quartz();
  for (const auto& grain : testGrains())
    for (Real h : {0.19 * kR, 0.7 * kR}) {
      const PhysicalCover pc(coverFor(grain, h), grain);
      const Eigen::VectorXd m = assembleLumpedMass(pc, mat);
      const Real want = mat.density() * grain.area();
      EXPECT_NEAR(m(Eigen::seq(0, Eigen::last, 2)).sum(), want, 1e-12 * want);
      EXPECT_NEAR(m(Eigen::seq(1, Eigen::last, 2)).sum(), want, 1e-12 * want);
      EXPECT_GT(m.minCoeff(), 0);
      for (const auto& e : pc.elements()) {  // lumped = row sums of the consistent mass
        const WeightMatrix M = consistentMass(e, mat);
        EXPECT_LE((M.rowwise().sum() - lumpedMass(e, mat)).norm(), 1e-12 * M.norm());
        EXPECT_LE((M - M.transpose()).norm(), 1e-14 * M.norm());
      }
    }
}

TEST(ElementMechanics, ConsistentMassOfAWholeTriangleIsTheClassicalOne) {
  // rho A / 12 [[2, 1, 1], [1, 2, 1], [1, 1, 2]] for a full linear triangle.
  const ElasticMaterial mat = quartz();
  const std::array<Vec2, 3> v = {Vec2(1e-5, 2e-5), Vec2(1.4e-5, 2.1e-5), Vec2(1.1e-5, 2.5e-5)};
  const ManifoldElement e(0, {0, 1, 2}, v, {v[0], v[1], v[2]});
  WeightMatrix want;
  want << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  want *= mat.density() * e.area() / 12;
  EXPECT_LE((consistentMass(e, mat) - want).norm(), 1e-12 * want.norm());
}

TEST(ElementMechanics, BodyForceAndTractionTotalsEqualTheirResultants) {
  const auto grain = square(0.13 * kR, -0.21 * kR, 2 * kR);
  const PhysicalCover pc(coverFor(grain, 0.33 * kR), grain);
  const Vec2 b(0, -2650 * 9.81);  // rho g [N/m^3]
  const Eigen::VectorXd f = assembleBodyForce(pc, b);
  const Vec2 total(f(Eigen::seq(0, Eigen::last, 2)).sum(), f(Eigen::seq(1, Eigen::last, 2)).sum());
  EXPECT_LE((total - b * grain.area()).norm(), 1e-12 * b.norm() * grain.area());
  // Traction on the top edge: resultant t L, no moment about the edge's midpoint.
  const Vec2 a0 = grain.vertex(2), a1 = grain.vertex(3);
  const Vec2 t(1e4, -3e5);  // [Pa]
  const Eigen::VectorXd ft = assembleBoundaryTraction(pc, a0, a1, t);
  const Vec2 tt(ft(Eigen::seq(0, Eigen::last, 2)).sum(), ft(Eigen::seq(1, Eigen::last, 2)).sum());
  const Real L = (a1 - a0).norm();
  EXPECT_LE((tt - t * L).norm(), 1e-12 * t.norm() * L);
  Real moment = 0;  // about the midpoint, with the patch forces at the patch positions
  const Vec2 mid = 0.5 * (a0 + a1);
  for (std::size_t p = 0; p < pc.patches().size(); ++p)
    moment += cross(pc.patches()[p].position - mid, Vec2(ft[2 * p], ft[2 * p + 1]));
  EXPECT_NEAR(moment, 0, 1e-12 * t.norm() * L * L);
}

/// Solves K u = f with u prescribed on `fixed` DOFs (values in u), returns the full u.
Eigen::VectorXd solveWithSupports(const Eigen::MatrixXd& K, const Eigen::VectorXd& f,
                                  const std::vector<Eigen::Index>& fixed, Eigen::VectorXd u) {
  std::vector<bool> isFixed(static_cast<std::size_t>(K.rows()), false);
  for (auto d : fixed) isFixed[static_cast<std::size_t>(d)] = true;
  std::vector<Eigen::Index> freeDofs;
  for (Eigen::Index d = 0; d < K.rows(); ++d)
    if (!isFixed[static_cast<std::size_t>(d)]) freeDofs.push_back(d);
  const Eigen::MatrixXd Kff = K(freeDofs, freeDofs);
  const Eigen::VectorXd rhs = f(freeDofs) - K(freeDofs, fixed) * u(fixed);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(Kff);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd uf = ldlt.solve(rhs);
  for (std::size_t i = 0; i < freeDofs.size(); ++i)
    u[freeDofs[i]] = uf[static_cast<Eigen::Index>(i)];
  return u;
}

// Square grain between two rigid plates: the bottom edge lies on mesh row 0 and the top edge on
// row 5 (h chosen so), so u_y = 0 / u_y = eps L on those rows' patches imposes the plates exactly
// (only those patches weigh a row line); x is free (frictionless plates) except one patch.
// Theory: sigma_xx = 0, sigma_yy = E' eps, eps_xx = -nu' eps, with (E', nu') = (E/(1-nu^2),
// nu/(1-nu)) in plane strain and (E, nu) in plane stress.
TEST(ElementMechanics, SquareBetweenPlatesUnderPrescribedStrainMatchesTheory) {
  const Real L = 2 * kR, eps = -1e-3;
  const int rowsUp = 5;
  const Real h = L / rowsUp / (std::sqrt(3.0) / 2);
  const auto grain = square(0.37 * kR, 0, L);
  for (PlaneModel model : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress}) {
    const ElasticMaterial mat = quartz(model);
    const PhysicalCover pc(coverFor(grain, h), grain);
    const Eigen::MatrixXd K(assembleStiffness(pc, mat));
    Eigen::VectorXd u = Eigen::VectorXd::Zero(K.rows());
    std::vector<Eigen::Index> fixed;
    for (std::size_t p = 0; p < pc.patches().size(); ++p) {
      const Real y = pc.patches()[p].position.y();
      const auto dy = static_cast<Eigen::Index>(2 * p + 1);
      if (std::abs(y) <= 1e-9 * h) fixed.push_back(dy), u[dy] = 0;
      if (std::abs(y - L) <= 1e-9 * h) fixed.push_back(dy), u[dy] = eps * L;
    }
    ASSERT_GE(fixed.size(), 4u);
    fixed.push_back(fixed.front() - 1);  // x of the first bottom patch
    u = solveWithSupports(K, Eigen::VectorXd::Zero(K.rows()), fixed, u);
    const Real nu = mat.poissonRatio(), E = mat.youngModulus();
    const bool strain = model == PlaneModel::PlaneStrain;
    const Real Ep = strain ? E / (1 - nu * nu) : E, nup = strain ? nu / (1 - nu) : nu;
    for (const auto& e : pc.elements()) {
      const ElementVector ue = gatherElementDisplacement(e, u);
      const Voigt s = elementStress(e, mat, ue), d = elementStrain(e, ue);
      EXPECT_NEAR(s[1], Ep * eps, 1e-10 * std::abs(Ep * eps));
      EXPECT_NEAR(s[0], 0, 1e-10 * std::abs(Ep * eps));
      EXPECT_NEAR(s[2], 0, 1e-10 * std::abs(Ep * eps));
      EXPECT_NEAR(d[0], -nup * eps, 1e-10 * std::abs(eps));
    }
  }
}

// Square grain on a frictionless support (bottom edge on mesh row 0), a pressure p on its top
// edge (not on a mesh line): sigma_yy = -p, sigma_xx = 0 and, in plane strain,
// eps_yy = -(1 - nu^2) p / E, eps_xx = nu (1 + nu) p / E.
TEST(ElementMechanics, SquareUnderUniaxialPressureMatchesPlaneStrainTheory) {
  const Real L = 2 * kR, p = 3e5;  // 300 kPa
  const auto grain = square(0.21 * kR, 0, L);
  const ElasticMaterial mat = quartz();
  const Real E = mat.youngModulus(), nu = mat.poissonRatio();
  for (Real h : {0.47 * kR, 0.31 * kR}) {
    const PhysicalCover pc(coverFor(grain, h), grain);
    const Eigen::MatrixXd K(assembleStiffness(pc, mat));
    const Eigen::VectorXd f =
        assembleBoundaryTraction(pc, grain.vertex(2), grain.vertex(3), Vec2(0, -p));
    std::vector<Eigen::Index> fixed;
    for (std::size_t q = 0; q < pc.patches().size(); ++q)
      if (std::abs(pc.patches()[q].position.y()) <= 1e-9 * h)
        fixed.push_back(static_cast<Eigen::Index>(2 * q + 1));
    ASSERT_GE(fixed.size(), 2u);
    fixed.push_back(fixed.front() - 1);
    const Eigen::VectorXd u = solveWithSupports(K, f, fixed, Eigen::VectorXd::Zero(K.rows()));
    for (const auto& e : pc.elements()) {
      const ElementVector ue = gatherElementDisplacement(e, u);
      const Voigt s = elementStress(e, mat, ue), d = elementStrain(e, ue);
      EXPECT_NEAR(s[1], -p, 1e-10 * p);
      EXPECT_NEAR(s[0], 0, 1e-10 * p);
      EXPECT_NEAR(s[2], 0, 1e-10 * p);
      EXPECT_NEAR(d[1], -(1 - nu * nu) * p / E, 1e-10 * p / E);
      EXPECT_NEAR(d[0], nu * (1 + nu) * p / E, 1e-10 * p / E);
    }
  }
}

TEST(ElementMechanics, BadMaterialInputsAreRejected) {
  for (Real E :
       {0.0, -1e9, std::numeric_limits<Real>::infinity(), std::numeric_limits<Real>::quiet_NaN()})
    expectInputError([&] { ElasticMaterial(E, 0.3, 2650); }, "young_modulus");
  for (Real nu : {-1.0, -1.5, 0.5, 0.7, std::numeric_limits<Real>::quiet_NaN()})
    for (PlaneModel model : {PlaneModel::PlaneStrain, PlaneModel::PlaneStress})
      expectInputError([&] { ElasticMaterial(1e9, nu, 2650, model); }, "poisson_ratio");
  for (Real rho : {0.0, -2650.0, std::numeric_limits<Real>::quiet_NaN()})
    expectInputError([&] { ElasticMaterial(1e9, 0.3, rho); }, "density");
  EXPECT_NO_THROW(ElasticMaterial(1e9, -0.99, 1));
  EXPECT_NO_THROW(ElasticMaterial(1e9, 0.499, 1));
}

}  // namespace
}  // namespace capnmm
