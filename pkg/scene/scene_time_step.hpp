// SPDX-License-Identifier: MIT
// scene_time_step.hpp: the stable explicit time step of a whole Scene (deformable grains, rigid
// bodies, contact springs) and the per-body bounds used by density scaling. 2D, SI.
//
// With M^-1 (K + K_c) the step matrix, Weyl's inequality bounds its largest eigenvalue by the
// largest elastic one (block diagonal over the grains: the largest Gershgorin bound of any
// grain, maxFrequencyBound) plus the contact one: a spring kn between two boundary points of
// point masses >= m_min has omega^2 <= 2 kn / m_min, and s springs on one point at most s times
// that. Central differences are stable below 2 / omega (coupledTimeStep in
// multi_grain_stepper.hpp is the same bound for deformable grains only).
#pragma once

#include "scene/body.hpp"

namespace capnmm {

class Scene;

/// The two parts of a body's frequency bound [rad^2/s^2].
struct FrequencyBound {
  Real elastic = 0;  ///< omega_hat^2 of its elements (0 for rigid bodies)
  Real contact = 0;  ///< 2 s kn / m_min over its boundary points (0 if fixed)
};

/// Mass that a point force on the body's boundary sees, minimised over the boundary vertices:
/// deformable, contactPointMass of each vertex; rigid, 1 / (1/m + r^2/I) with the free DOFs
/// only (r the farthest vertex); +inf for a fixed body [kg/m].
Real smallestPointMass(const Body& body);

/// Bounds of one body with contact stiffness kn [Pa] and s springs per point [-].
FrequencyBound frequencyBound(const Body& body, Real kn, Real springsPerPoint);

/// The largest contact stiffness any engine of the scene can create [Pa].
Real sceneContactStiffness(const Scene& scene);

/// 2 / sqrt(max elastic + max contact) over the bodies [s]; +inf if nothing can move.
Real sceneCriticalTimeStep(const Scene& scene);

}  // namespace capnmm
