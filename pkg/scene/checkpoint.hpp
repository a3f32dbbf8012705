// SPDX-License-Identifier: MIT
// checkpoint.hpp: save and restore the dynamic state of a Scene (a restart file, JSON), so a
// long run can stop and go on. The script rebuilds the same scene, then loads the state.
#pragma once

#include <string>

namespace capnmm {

class Scene;

/// Writes, atomically: the clock, the fixed dt (if any), the energies, every body's state
/// (grains: u, v, inertia per DOF, damping work, step counters, fixed; rigid bodies: position,
/// angle, velocities, blocked DOFs, applied loads, mass scale) and, per engine, its periodic
/// counters, an NmmIntegrator's FIRE state, an InteractionLoop's contact histories (and
/// pendular bridges) and a CapillaryEngine's control targets, solve step and count, applied
/// loads and last result.
/// Doubles round-trip exactly.
void saveCheckpoint(const Scene& scene, const std::string& path);

/// Restores a checkpoint into a scene with the same bodies (kinds, vertex and patch counts, in
/// order) and the same engine list (class names, in order); the continued run is then bit for
/// bit the uninterrupted one. Throws InputError naming the mismatch or the bad field; the scene
/// is changed only if the whole file is valid.
void loadCheckpoint(Scene& scene, const std::string& path);

}  // namespace capnmm
