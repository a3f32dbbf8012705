// SPDX-License-Identifier: MIT
// engine.hpp: Engine and PeriodicEngine, the stages of a Scene's time step run in O.engines
// order (YADE's Engine / PeriodicEngine).
#pragma once

#include <string>

#include "core/math.hpp"

namespace capnmm {

class Scene;

/// Engine: one stage of every time step.
class Engine {
 public:
  virtual ~Engine() = default;
  /// Runs the stage on `scene`.
  virtual void action(Scene& scene) = 0;
  /// The class name as Python shows it.
  virtual std::string className() const = 0;
  /// True if this step should run it (PeriodicEngine: by period).
  virtual bool isActivated(const Scene&) { return true; }
  /// The largest normal contact stiffness this engine can create for the pair of bodies'
  /// materials (used by the critical time step) [N/m per m]; 0 if it makes no contacts.
  virtual Real contactStiffnessBound(const Scene&) const { return 0; }
  /// How far outside a body this engine detects contacts (sizes the collider's boxes) [m].
  virtual Real detectionReach() const { return 0; }

  bool dead = false;  ///< skipped when true
  std::string label;  ///< user's name for it
  /// Wall time spent in action() while Scene::timingEnabled (YADE's execTime) [ns].
  long long execTime = 0;
  long execCount = 0;  ///< calls of action() while Scene::timingEnabled [-]
};

/// PeriodicEngine: runs every iterPeriod steps and/or every virtPeriod of simulated time; with
/// both 0 it runs every step. The first step always runs it unless initRun is false.
class PeriodicEngine : public Engine {
 public:
  bool isActivated(const Scene& scene) override;

  long iterPeriod = 0;  ///< steps between runs (0: unused) [-]
  Real virtPeriod = 0;  ///< simulated time between runs (0: unused) [s]
  bool initRun = true;  ///< run at the first step it sees
  long nDo = -1;        ///< runs left (-1: unlimited)
  long iterLast = -1;   ///< step of the last run
  Real virtLast = 0;    ///< time of the last run [s]
  long nDone = 0;       ///< runs so far
};

}  // namespace capnmm
