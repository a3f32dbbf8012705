// SPDX-License-Identifier: MIT
// A square NMM grain squeezed between two rigid frictionless plates, the top one driven at a
// prescribed velocity: at rest the plate force and the grain's strain obey plane-strain
// uniaxial stress, sigma_yy = E/(1 - nu^2) eps_yy and eps_xx = -nu/(1 - nu) eps_yy.
//
// The plates touch the grain at its corners (vertex-edge contacts), so the fields are not
// uniform; the test uses the exact averages instead. For a body in equilibrium,
// <sigma> = (1/A) sum_contacts x (x) F (the moment of the boundary forces), so
// <sigma_yy> = F / a for the plate force F per unit thickness on a grain of width a, and
// <sigma_xx> = 0 with frictionless plates; <eps> is the area average of the element strains.
// Linear elasticity holds pointwise, hence for the averages: <sigma> = D <eps>. The check is
// thus on equilibrium (contact forces balanced by the elements' stresses through the weights),
// on the plane-strain D and on quasi-static loading.
#include <gtest/gtest.h>

#include <cstdio>

#include "integrator/corotational_forces.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

TEST(GrainBetweenPlates, PrescribedStrainGivesPlaneStrainStressAndPoissonExpansion) {
  const Real a = 1e-3, E = 1e8, nu = 0.3, rho = 2650, h = a / 4;
  Scene scene;
  const int bottom = scene.addBody(testing::wall(box({-0.5 * a, -a}, {1.5 * a, 0}), E, 0));
  const int top = scene.addBody(testing::wall(box({-0.5 * a, a}, {1.5 * a, 2 * a}), E, 0));
  const int g = scene.addBody(testing::grain(box({0, 0}, {a, a}), E, nu, rho, h, 0));
  scene.trackEnergy = true;
  auto integrator = testing::standardEngines(scene, 0.05 * h);
  integrator->damping.localDamping = 0.3;

  // Drive the top plate down by 1.1e-3 a at v = 2e-4 c_p (quasi-static), then hold it.
  const Real travel = 1.1e-3 * a, v = 0.01;
  scene.body(top).rigid().velocity = Vec2(0, -v);
  const long loadSteps = std::lround(travel / v / scene.timeStep());
  scene.run(loadSteps);
  scene.body(top).rigid().velocity = Vec2(0, 0);
  long steps = 0;
  while (steps < 200000 && !(steps > 2000 && scene.unbalancedForce < 1e-6)) {
    scene.run(500);
    steps += 500;
  }
  const Body& grain = scene.body(g);
  const auto responses =
      elementResponses(grain.grain().cover, grain.grain().material, grain.grain().state.u);
  Voigt meanStrain = Voigt::Zero();
  Real area = 0;
  for (std::size_t e = 0; e < responses.size(); ++e) {
    const Real A = grain.grain().cover.elements()[e].area();
    meanStrain += A * responses[e].strain;
    area += A;
  }
  meanStrain /= area;
  const Real force = scene.body(top).rigid().force.y();  // the grain pushes the plate up
  const Real sigma = -force / a;                         // <sigma_yy> (compression < 0)
  const Real planeStrainModulus = E / (1 - nu * nu);
  const Real poisson = -nu / (1 - nu);
  std::printf(
      "plates: %ld + %ld steps, unbalanced %.2e, <eps_yy> %.4e, <eps_xx> %.4e, sigma %.4e Pa, "
      "E' eps %.4e Pa (ratio - 1 = %.2e), eps_xx / eps_yy %.5f vs %.5f (ratio - 1 = %.2e), "
      "bottom force %.4e N/m\n",
      loadSteps, steps, scene.unbalancedForce, meanStrain[1], meanStrain[0], sigma,
      planeStrainModulus * meanStrain[1], sigma / (planeStrainModulus * meanStrain[1]) - 1,
      meanStrain[0] / meanStrain[1], poisson, meanStrain[0] / meanStrain[1] / poisson - 1,
      scene.body(bottom).rigid().force.y());
  // The plate travel is the grain's mean shortening plus the local indentation under the four
  // corner point loads (a 2D point load indents by ~F/E, here comparable to a <eps>) and the
  // penalty overlaps; so the grain shortens, but by less than the plates moved.
  EXPECT_LT(meanStrain[1], 0);
  EXPECT_GT(meanStrain[1], -travel / a);
  EXPECT_NEAR(sigma / (planeStrainModulus * meanStrain[1]), 1, 0.01);
  EXPECT_NEAR(meanStrain[0] / meanStrain[1] / poisson, 1, 0.02);
  EXPECT_NEAR(scene.body(bottom).rigid().force.y(), -force, 1e-3 * std::abs(force));
  // The driven plate's work went into strain, contact springs and damping.
  const EnergyTracker& en = scene.energy;
  std::printf(
      "plates: boundary work %.4e J/m = elastic %.4e + contact %.4e + damping %.4e + "
      "kinetic %.2e; balance %.2e\n",
      en.boundaryWork, en.elastic, en.contact, en.damping, en.kinetic, en.total());
  EXPECT_GT(en.boundaryWork, 0);
  EXPECT_LT(std::abs(en.total()), 1e-2 * en.boundaryWork);
}

}  // namespace
}  // namespace capnmm
