// SPDX-License-Identifier: MIT
// grain_mat.hpp: GrainMat, the contact properties of a grain material; 2D, per unit thickness, SI.
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// GrainMat: Young's modulus, interface friction angle and cohesion of a grain material.
struct GrainMat {
  Real youngModulus = 1e9;  ///< E [Pa]
  Real frictionAngle = 0;   ///< interface friction angle phi, in [0, pi/2) [rad]
  Real cohesion = 0;        ///< interface cohesion c >= 0 [Pa]

  /// Throws InputError naming the field for E <= 0, phi outside [0, pi/2), c < 0 or non-finite.
  void validate() const;
};

}  // namespace capnmm
