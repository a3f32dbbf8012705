// SPDX-License-Identifier: MIT
#include "integrator/corotational_element.hpp"

#include <array>

namespace capnmm {

namespace {

// F = I + sum_k u_k g_k^T from the three weight gradients g.
Mat2 gradientOf(const Vec2* g, const ElementVector& ue) {
  Mat2 F = Mat2::Identity();
  for (int k = 0; k < 3; ++k) F += ue.segment<2>(2 * k) * g[k].transpose();
  return F;
}

// corotationalResponse of an element of area `area` and weight gradients g, but for the angle of
// R (left 0: the force path needs R, not its angle), which goes to R.
inline CorotationalResponse respond(const Vec2* g, Real area, const ElasticMaterial& material,
                                    const ElementVector& ue, Mat2& R) {
  CorotationalResponse r;
  r.F = gradientOf(g, ue);
  const PolarDecomposition pd = polarDecompose(r.F);
  R = pd.R;
  // U - I = R^T (I + H) - I = (R^T - I) + R^T H, H = F - I: no absolute positions involved.
  const Mat2 H = r.F - Mat2::Identity();
  Mat2 strain = (pd.R.transpose() - Mat2::Identity()) + pd.R.transpose() * H;
  strain = 0.5 * (strain + strain.transpose());
  r.strain = Voigt(strain(0, 0), strain(1, 1), 2 * strain(0, 1));
  r.stress = material.elasticity() * r.strain;
  Mat2 sigma;
  sigma << r.stress[0], r.stress[2], r.stress[2], r.stress[1];
  const Mat2 P = pd.R * sigma;  // first Piola-Kirchhoff stress of this model [Pa]
  for (int k = 0; k < 3; ++k) r.force.segment<2>(2 * k) = area * P * g[k];
  r.energy = 0.5 * area * r.stress.dot(r.strain);
  return r;
}

// The three weight gradients of e.
std::array<Vec2, 3> gradients(const ManifoldElement& e) {
  return {e.weights().gradient(0), e.weights().gradient(1), e.weights().gradient(2)};
}

}  // namespace

Mat2 deformationGradient(const ManifoldElement& e, const ElementVector& ue) {
  return gradientOf(gradients(e).data(), ue);
}

CorotationalResponse corotationalResponse(const ManifoldElement& e, const ElasticMaterial& material,
                                          const ElementVector& ue) {
  PolarDecomposition pd;
  CorotationalResponse r = respond(gradients(e).data(), e.area(), material, ue, pd.R);
  r.rotation = pd.angle();
  return r;
}

ElementVector corotationalForce(const Vec2* gradients, Real area, const ElasticMaterial& material,
                                const ElementVector& ue) {
  Mat2 R;
  return respond(gradients, area, material, ue, R).force;
}

Voigt stressInGlobalFrame(const CorotationalResponse& r) {
  const PolarDecomposition pd = polarDecompose(r.F);
  Mat2 sigma;
  sigma << r.stress[0], r.stress[2], r.stress[2], r.stress[1];
  const Mat2 s = pd.R * sigma * pd.R.transpose();
  return Voigt(s(0, 0), s(1, 1), s(0, 1));
}

}  // namespace capnmm
