// SPDX-License-Identifier: MIT
#include "scene/ForceResetter.hpp"

#include "scene/scene.hpp"

namespace capnmm {

void ForceResetter::action(Scene& scene) {
  for (const auto& b : scene.bodies()) {
    if (b->isDeformable()) {
      GrainState& s = b->grain().state;
      s.externalForce.setZero();
      s.forcesCurrent = false;
    } else {
      b->rigid().force.setZero();
      b->rigid().torque = 0;
    }
  }
}

}  // namespace capnmm
