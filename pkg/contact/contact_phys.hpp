// SPDX-License-Identifier: MIT
// contact_phys.hpp: ContactPhys, the penalty stiffnesses and strength of a grain-grain contact;
// 2D, per unit thickness, SI.
#pragma once

#include "core/math.hpp"

namespace capnmm {

/// ContactPhys: normal and shear penalty stiffness, friction and cohesion of one contact.
struct ContactPhys {
  Real kn = 0;           ///< normal penalty stiffness [N/m per m thickness = Pa]
  Real ks = 0;           ///< shear penalty stiffness [N/m per m thickness = Pa]
  Real tanFriction = 0;  ///< tan(phi) [-]
  Real cohesion = 0;     ///< c [Pa]; the cohesive force is c * geom.length [N/m]
};

}  // namespace capnmm
