// SPDX-License-Identifier: MIT
// ForceResetter.hpp: ForceResetter, the first engine of a step: clears the forces of every body.
#pragma once

#include "scene/engine.hpp"

namespace capnmm {

/// ForceResetter: external patch forces of grains and force/torque of rigid bodies set to 0.
class ForceResetter : public Engine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "ForceResetter"; }
};

}  // namespace capnmm
