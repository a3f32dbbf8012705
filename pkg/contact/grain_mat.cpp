// SPDX-License-Identifier: MIT
#include "contact/grain_mat.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

void GrainMat::validate() const {
  if (!(youngModulus > 0) || !std::isfinite(youngModulus))
    throw inputError("young_modulus: must be a finite number > 0 (got ", youngModulus, " Pa)");
  if (!(frictionAngle >= 0 && frictionAngle < kPi / 2))
    throw inputError("friction_angle: must be in [0, pi/2) (got ", frictionAngle, " rad)");
  if (!(cohesion >= 0) || !std::isfinite(cohesion))
    throw inputError("cohesion: must be a finite number >= 0 (got ", cohesion, " Pa)");
}

}  // namespace capnmm
