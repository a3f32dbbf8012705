// SPDX-License-Identifier: MIT
#include "scene/scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "scene/scene_time_step.hpp"

namespace capnmm {

bool PeriodicEngine::isActivated(const Scene& scene) {
  if (nDo >= 0 && nDone >= nDo) return false;
  const bool first = iterLast < 0;
  bool run = first && initRun;
  if (!first) {
    if (iterPeriod > 0 && scene.iter - iterLast >= iterPeriod) run = true;
    if (virtPeriod > 0 && scene.time - virtLast >= virtPeriod) run = true;
    if (iterPeriod <= 0 && virtPeriod <= 0) run = true;
  }
  if (first && !initRun) iterLast = scene.iter, virtLast = scene.time;
  if (run) iterLast = scene.iter, virtLast = scene.time, ++nDone;
  return run;
}

int Scene::addBody(std::shared_ptr<Body> body) {
  if (!body) throw inputError("body: is None");
  if (std::find(bodies_.begin(), bodies_.end(), body) != bodies_.end())
    throw inputError("body: already in the scene (id ", body->id, ")");
  body->id = static_cast<int>(bodies_.size());
  automaticDt_ = 0;
  bodies_.push_back(std::move(body));
  return bodies_.back()->id;
}

Body& Scene::body(int id) {
  if (id < 0 || id >= static_cast<int>(bodies_.size()))
    throw inputError("id: no body ", id, " (the scene has ", bodies_.size(), ")");
  return *bodies_[static_cast<std::size_t>(id)];
}

const Body& Scene::body(int id) const { return const_cast<Scene*>(this)->body(id); }

void Scene::clear() {
  for (auto& b : bodies_) b->id = -1;
  *this = Scene();
}

Real Scene::criticalTimeStep() const { return sceneCriticalTimeStep(*this); }

Real Scene::timeStep() const {
  if (fixedDt_ > 0) return fixedDt_;
  if (!(automaticDt_ > 0)) {
    const Real critical = criticalTimeStep();
    automaticDt_ = std::isfinite(critical) ? timeStepSafety * critical : 0;
  }
  return automaticDt_;
}

void Scene::checkTimeStep(Real dt) const {
  const Real critical = criticalTimeStep();
  if (dt > critical)
    throw inputError("dt: ", dt, " s is above the critical time step ", critical,
                     " s of this scene (use a smaller dt, density scaling, or the automatic step)");
}

void Scene::setTimeStep(Real dt) {
  if (!std::isfinite(dt) || dt < 0)
    throw inputError("dt: must be a finite number >= 0 (got ", dt, " s; 0 = automatic)");
  if (dt > 0) checkTimeStep(dt);
  fixedDt_ = dt;
  automaticDt_ = 0;
}

void Scene::scaleDensityForTimeStep(Real dt) {
  if (!std::isfinite(dt) || dt <= 0)
    throw inputError("dt: must be a finite number > 0 (got ", dt, " s)");
  if (!(timeStepSafety > 0 && timeStepSafety <= 1))
    throw inputError("time_step_safety: must be in (0, 1] (got ", timeStepSafety, ")");
  // Each body gets half of the allowed omega^2 for its elastic and half for its contact part, so
  // the scene's max elastic + max contact stays below (2 safety / dt)^2. Grains: selective
  // scaling of the DOFs that need it; rigid bodies: a uniform factor.
  const Real half = 0.5 * std::pow(2 * timeStepSafety / dt, 2);
  const Real kn = sceneContactStiffness(*this);
  for (auto& b : bodies_) {
    b->setMassScale(1);
    if (b->isDeformable()) {
      b->raiseInertia(half, kn > 0 ? 2 * springsPerPoint * kn / half : 0);
      continue;
    }
    const FrequencyBound f = frequencyBound(*b, kn, springsPerPoint);
    b->setMassScale(std::max<Real>(1, std::max(f.elastic, f.contact) / half * (1 + 1e-12)));
  }
  fixedDt_ = 0;
  setTimeStep(dt);
}

void Scene::run(long count) {
  if (count < 0) throw inputError("count: must be >= 0 (got ", count, ")");
  if (!(timeStepSafety > 0 && timeStepSafety <= 1))
    throw inputError("time_step_safety: must be in (0, 1] (got ", timeStepSafety, ")");
  automaticDt_ = 0;
  if (fixedDt_ > 0) checkTimeStep(fixedDt_);
  for (long i = 0; i < count; ++i) step();
}

void Scene::step() {
  for (const auto& e : engines) {
    if (!e || e->dead || !e->isActivated(*this)) continue;
    if (!timingEnabled) {
      e->action(*this);
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    e->action(*this);
    e->execTime += std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::steady_clock::now() - start)
                       .count();
    ++e->execCount;
  }
  time += timeStep();
  ++iter;
}

}  // namespace capnmm
