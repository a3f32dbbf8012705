// SPDX-License-Identifier: MIT
#include "cover/elastic_material.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

ElasticMaterial::ElasticMaterial(Real youngModulus, Real poissonRatio, Real density,
                                 PlaneModel model)
    : E_(youngModulus), nu_(poissonRatio), rho_(density), model_(model) {
  if (!(E_ > 0) || !std::isfinite(E_))
    throw inputError("young_modulus: must be a finite number > 0 (got ", E_, " Pa)");
  if (!(nu_ > -1 && nu_ < 0.5))
    throw inputError("poisson_ratio: must be in (-1, 0.5) (got ", nu_, ")");
  if (!(rho_ > 0) || !std::isfinite(rho_))
    throw inputError("density: must be a finite number > 0 (got ", rho_, " kg/m^3)");
  if (model_ == PlaneModel::PlaneStrain) {
    const Real c = E_ / ((1 + nu_) * (1 - 2 * nu_));
    D_ << c * (1 - nu_), c * nu_, 0,  //
        c * nu_, c * (1 - nu_), 0,    //
        0, 0, c * (1 - 2 * nu_) / 2;
  } else {
    const Real c = E_ / (1 - nu_ * nu_);
    D_ << c, c * nu_, 0,  //
        c * nu_, c, 0,    //
        0, 0, c * (1 - nu_) / 2;
  }
}

}  // namespace capnmm
