// SPDX-License-Identifier: MIT
// elastic_material.hpp: ElasticMaterial, linear isotropic elasticity of a grain (plane strain or
// plane stress) and its density; 2D, per unit thickness, SI.
#pragma once

#include <Eigen/Core>

#include "core/math.hpp"

namespace capnmm {

/// The 2D reduction of 3D isotropic elasticity.
enum class PlaneModel {
  PlaneStrain,  ///< eps_zz = 0 (thick grains; the default)
  PlaneStress,  ///< sig_zz = 0 (thin plates)
};

/// Voigt vectors (xx, yy, xy): strain with engineering shear gamma_xy = 2 eps_xy, stress in Pa.
using Voigt = Eigen::Matrix<Real, 3, 1>;
/// Elasticity matrix D in Voigt form: sigma = D eps [Pa].
using ElasticityMatrix = Eigen::Matrix<Real, 3, 3>;

/// ElasticMaterial: Young's modulus E, Poisson's ratio nu, density rho, plane model; validated
/// on construction (E > 0, -1 < nu < 0.5, rho > 0, all finite), else InputError naming the field.
class ElasticMaterial {
 public:
  ElasticMaterial(Real youngModulus, Real poissonRatio, Real density,
                  PlaneModel model = PlaneModel::PlaneStrain);

  Real youngModulus() const { return E_; }   ///< E [Pa]
  Real poissonRatio() const { return nu_; }  ///< nu [-]
  Real density() const { return rho_; }      ///< rho [kg/m^3]
  PlaneModel planeModel() const { return model_; }

  /// D [Pa]. Plane strain: E/((1+nu)(1-2nu)) [[1-nu, nu, 0], [nu, 1-nu, 0], [0, 0, (1-2nu)/2]];
  /// plane stress: E/(1-nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1-nu)/2]].
  const ElasticityMatrix& elasticity() const { return D_; }
  /// Shear modulus G = E / (2 (1 + nu)) [Pa].
  Real shearModulus() const { return E_ / (2 * (1 + nu_)); }

 private:
  Real E_, nu_, rho_;
  PlaneModel model_;
  ElasticityMatrix D_;
};

}  // namespace capnmm
