// SPDX-License-Identifier: MIT
#include "contact/Ip2_GrainMat_GrainMat_ContactPhys.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

void Ip2_GrainMat_GrainMat_ContactPhys::validate() const {
  if (!(beta > 0) || !std::isfinite(beta))
    throw inputError("beta: must be a finite number > 0 (got ", beta, ")");
  if (!(ksRatio >= 0) || !std::isfinite(ksRatio))
    throw inputError("ks_ratio: must be a finite number >= 0 (got ", ksRatio, ")");
}

ContactPhys Ip2_GrainMat_GrainMat_ContactPhys::operator()(const GrainMat& m1,
                                                          const GrainMat& m2) const {
  validate();
  m1.validate();
  m2.validate();
  const Real e1 = m1.youngModulus, e2 = m2.youngModulus;
  ContactPhys p;
  p.kn = beta * 2 * e1 * e2 / (e1 + e2);
  p.ks = ksRatio * p.kn;
  p.tanFriction = std::tan(std::min(m1.frictionAngle, m2.frictionAngle));
  p.cohesion = std::min(m1.cohesion, m2.cohesion);
  return p;
}

}  // namespace capnmm
