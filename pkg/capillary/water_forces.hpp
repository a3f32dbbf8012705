// SPDX-License-Identifier: MIT
// water_forces.hpp: the forces of the final water on the bodies, from its boundary alone.
//
// Suction Sm pulls every wetted piece along the body's outward normal; surface tension Ts pulls
// each contact line along the meniscus that leaves it. A free chain that is one meniscus arc
// from contact line to contact line is what makes a water region's forces sum to zero; any
// other free chain is closed by end forces that balance its region, and reported.
#pragma once

#include <vector>

#include "capillary/bridge_region.hpp"
#include "capillary/water_boundary.hpp"

namespace capnmm {

/// A free chain that is not a meniscus, closed by forces at its ends.
struct UnbalancedChain {
  FreeChain chain;
  Vec2 residual{0, 0};  ///< net force it would leave on the water's bodies unclosed [N/m]
  Real change = 0;      ///< largest change of a contact line's force the closing made [N/m]
};

/// Fills out.bodies, out.menisci, out.nMenisci and out.chi from the water's boundary.
/// `menisci`: every meniscus the distribution built (a chain is matched to one by its contact
/// points, or is an arc of radius r through its ends); `contactTolerance` [m]: a straight chain
/// this short between two bodies closes a contact, and its suction is shared by the two. A chain
/// that is no meniscus gets the nearest end forces that balance its region (closingForces);
/// those chains are returned.
std::vector<UnbalancedChain> addWaterForces(const WaterBoundary& boundary,
                                            const std::vector<Meniscus>& menisci,
                                            const std::vector<CapillaryBody>& bodies, Real radius,
                                            Real surfaceTension, Real contactTolerance,
                                            Real tolerance, CapillaryResult& out);

}  // namespace capnmm
