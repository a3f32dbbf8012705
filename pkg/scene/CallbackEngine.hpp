// SPDX-License-Identifier: MIT
// CallbackEngine.hpp: CallbackEngine, a periodic engine running a user function (YADE's
// PyRunner; the Python module binds Python callables to it).
#pragma once

#include <functional>

#include "scene/engine.hpp"

namespace capnmm {

/// CallbackEngine: calls `command(scene)` when activated (iterPeriod / virtPeriod).
class CallbackEngine : public PeriodicEngine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "PyRunner"; }

  std::function<void(Scene&)> command;  ///< what to run
};

}  // namespace capnmm
