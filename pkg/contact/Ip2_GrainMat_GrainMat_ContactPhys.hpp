// SPDX-License-Identifier: MIT
// Ip2_GrainMat_GrainMat_ContactPhys.hpp: contact stiffness and strength from two grain
// materials; 2D, per unit thickness, SI.
#pragma once

#include "contact/contact_phys.hpp"
#include "contact/grain_mat.hpp"

namespace capnmm {

/// Ip2_GrainMat_GrainMat_ContactPhys: kn = beta * E_h, E_h = 2 E1 E2 / (E1 + E2) (harmonic
/// mean), ks = ksRatio * kn, phi = min(phi1, phi2), c = min(c1, c2).
class Ip2_GrainMat_GrainMat_ContactPhys {
 public:
  Real beta = 10;      ///< kn / E_h, dimensionless penalty factor [-]
  Real ksRatio = 0.5;  ///< ks / kn [-]

  /// Throws InputError naming the field (beta <= 0, ks_ratio < 0, or a bad material).
  void validate() const;

  ContactPhys operator()(const GrainMat& m1, const GrainMat& m2) const;
};

}  // namespace capnmm
