// SPDX-License-Identifier: MIT
#include "scene/CallbackEngine.hpp"

#include "core/errors.hpp"

namespace capnmm {

void CallbackEngine::action(Scene& scene) {
  if (!command) throw inputError("command: PyRunner '", label, "' has nothing to run");
  command(scene);
}

}  // namespace capnmm
