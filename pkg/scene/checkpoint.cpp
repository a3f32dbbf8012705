// SPDX-License-Identifier: MIT
#include "scene/checkpoint.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/errors.hpp"
#include "io/json_io.hpp"
#include "scene/CapillaryEngine.hpp"
#include "scene/InteractionLoop.hpp"
#include "scene/NmmIntegrator.hpp"
#include "scene/scene.hpp"

namespace capnmm {

namespace {

using Json = nlohmann::json;
constexpr const char* kFormat = "capnmm-checkpoint";
constexpr int kVersion = 2;  // 2: NmmIntegrator keeps FIRE's state

Json vectorJson(const Eigen::VectorXd& v, const std::string& field) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) throw inputError(field, "[", i, "]: not finite (", v[i], ")");
    a.push_back(v[i]);
  }
  return a;
}

Real finite(Real x, const std::string& field) {
  if (!std::isfinite(x)) throw inputError(field, ": not finite (", x, ")");
  return x;
}

Json vec2Json(const Vec2& v, const std::string& field) {
  return Json::array({finite(v.x(), field + ".x"), finite(v.y(), field + ".y")});
}

Json bodyJson(const Body& b) {
  const std::string f = "bodies[" + std::to_string(b.id) + "]";
  Json j;
  j["vertices"] = b.reference().size();
  j["fixed"] = b.fixed();
  if (b.isDeformable()) {
    const GrainState& s = b.grain().state;
    j["kind"] = "deformable";
    j["mass"] = vectorJson(s.mass, f + ".mass");
    j["patches"] = b.grain().cover.patches().size();
    j["u"] = vectorJson(s.u, f + ".u");
    j["v"] = vectorJson(s.v, f + ".v");
    j["dampingDissipation"] = finite(s.dampingDissipation, f + ".dampingDissipation");
    j["time"] = s.time;
    j["steps"] = s.steps;
    j["midStep"] = s.midStep;
  } else {
    const RigidState& s = b.rigid();
    j["kind"] = "rigid";
    j["massScale"] = b.massScale();
    j["position"] = vec2Json(s.position, f + ".position");
    j["angle"] = finite(s.angle, f + ".angle");
    j["velocity"] = vec2Json(s.velocity, f + ".velocity");
    j["angularVelocity"] = finite(s.angularVelocity, f + ".angularVelocity");
    j["blocked"] = s.blocked;
    j["appliedForce"] = vec2Json(s.appliedForce, f + ".appliedForce");
    j["appliedTorque"] = finite(s.appliedTorque, f + ".appliedTorque");
    j["dampingDissipation"] = finite(s.dampingDissipation, f + ".dampingDissipation");
    j["steps"] = s.steps;
  }
  return j;
}

// The capillary engine's dynamic state: control targets, solve counters, loads, last result.
Json capillaryJson(const CapillaryEngine& c, const std::string& f) {
  Json loads = Json::array();
  for (std::size_t k = 0; k < c.loads().size(); ++k) {
    const BoundaryLoad& l = c.loads()[k];
    const std::string g = f + ".loads[" + std::to_string(k) + "]";
    loads.push_back({{"body", l.body},
                     {"edge", l.edge},
                     {"t", finite(l.t, g + ".t")},
                     {"force", vec2Json(l.force, g + ".force")}});
  }
  return {{"radius", finite(c.radius, f + ".radius")},
          {"suction", finite(c.suction, f + ".suction")},
          {"waterArea", finite(c.waterArea, f + ".waterArea")},
          {"lastUpdate", c.lastUpdate()},
          {"updates", c.updates()},
          {"loads", loads},
          {"result", c.result() ? Json(capillaryResultToJson(*c.result())) : Json()}};
}

Json engineJson(const Engine& e, std::size_t index) {
  Json j;
  j["class"] = e.className();
  if (const auto* c = dynamic_cast<const CapillaryEngine*>(&e))
    j["capillary"] = capillaryJson(*c, "engines[" + std::to_string(index) + "].capillary");
  if (const auto* p = dynamic_cast<const PeriodicEngine*>(&e))
    j["periodic"] = {{"iterLast", p->iterLast}, {"virtLast", p->virtLast}, {"nDone", p->nDone}};
  if (const auto* n = dynamic_cast<const NmmIntegrator*>(&e))
    j["fire"] = {{"alpha", n->fireState.alpha},
                 {"positiveSteps", n->fireState.positiveSteps},
                 {"stops", n->fireState.stops}};
  if (const auto* loop = dynamic_cast<const InteractionLoop*>(&e)) {
    Json contacts = Json::array();
    for (const auto& [k, h] : loop->penaltyLaw().histories())
      contacts.push_back({k.vertexBody, k.vertexIndex, k.edgeBody, k.edgeIndex, h.shearForce,
                          h.tangentialPosition, h.slip, h.slipWork,
                          h.state == ContactState::Sliding ? 2 : 1});
    j["contacts"] = contacts;
    j["slipWork"] = loop->penaltyLaw().totalSlipWork();
    if (loop->pendularLaw) {
      Json bridges = Json::array();
      for (const auto& [a, b] : loop->pendularLaw->bridgePairs()) bridges.push_back({a, b});
      j["bridges"] = bridges;
    }
  }
  return j;
}

// Largest magnitude of any number in a checkpoint (SI units) [-]: far above any state of a
// scene, far below where squares of it overflow.
constexpr Real kLargestNumber = 1e100;
// Largest step count or index: exact in a double, and far from overflowing a long when a period
// is added [-].
constexpr long kLargestCount = 1L << 53;

// A finite number of magnitude below kLargestNumber, else an InputError naming the field (a NaN
// is written as null).
Real numberFrom(const Json& x, const std::string& field) {
  if (!x.is_number() || !(std::abs(x.get<Real>()) <= kLargestNumber))
    throw inputError(field, ": must be a finite number of magnitude below ", kLargestNumber,
                     " (got ", x.dump(), ")");
  return x.get<Real>();
}

// A whole number in [least, kLargestCount], read without a float-to-integer conversion.
long countFrom(const Json& x, const std::string& field, long least = 0) {
  bool whole = x.is_number_integer();
  std::int64_t n = 0;
  if (whole && x.is_number_unsigned()) {
    const std::uint64_t u = x.get<std::uint64_t>();
    whole = u <= static_cast<std::uint64_t>(kLargestCount);
    n = whole ? static_cast<std::int64_t>(u) : 0;
  } else if (whole) {
    n = x.get<std::int64_t>();
  }
  if (!whole || n < least || n > kLargestCount)
    throw inputError(field, ": must be a whole number in [", least, ", 2^53] (got ", x.dump(),
                     ")");
  return static_cast<long>(n);
}

// All the digits of x.
std::string exactly(Real x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// A body id of the scene.
int bodyFrom(const Json& x, const std::string& field, const Scene& scene) {
  const long id = countFrom(x, field);
  if (static_cast<std::size_t>(id) >= scene.bodies().size())
    throw inputError(field, ": ", id, " is not a body id (the scene has ", scene.bodies().size(),
                     " bodies)");
  return static_cast<int>(id);
}

Eigen::VectorXd vectorFrom(const Json& a, std::size_t size, const std::string& field) {
  if (!a.is_array() || a.size() != size)
    throw inputError(field, ": must be an array of ", size, " numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i)
    v[static_cast<Eigen::Index>(i)] = numberFrom(a[i], field + "[" + std::to_string(i) + "]");
  return v;
}

Vec2 vec2From(const Json& a, const std::string& field) {
  const Eigen::VectorXd v = vectorFrom(a, 2, field);
  return Vec2(v[0], v[1]);
}

// Reads a capillary engine's state (capillaryJson) into c; with apply = false only checks.
void restoreCapillary(const Json& j, CapillaryEngine& c, const Scene& scene, const std::string& f,
                      bool apply) {
  const Real radius = numberFrom(j.at("radius"), f + ".radius");
  const Real suction = numberFrom(j.at("suction"), f + ".suction");
  const Real waterArea = numberFrom(j.at("waterArea"), f + ".waterArea");
  if (!(radius >= 0 && suction >= 0 && waterArea >= 0) ||
      (radius > 0) + (suction > 0) + (waterArea > 0) != 1)
    throw inputError(f, ": exactly one of radius, suction, waterArea must be > 0, none < 0 (got ",
                     radius, ", ", suction, ", ", waterArea, ")");
  const long lastUpdate = countFrom(j.at("lastUpdate"), f + ".lastUpdate");
  const long updates = countFrom(j.at("updates"), f + ".updates");
  std::vector<BoundaryLoad> loads;
  const Json& ls = j.at("loads");
  if (!ls.is_array()) throw inputError(f, ".loads: must be an array");
  for (std::size_t k = 0; k < ls.size(); ++k) {
    const std::string g = f + ".loads[" + std::to_string(k) + "]";
    BoundaryLoad l;
    l.body = bodyFrom(ls[k].at("body"), g + ".body", scene);
    l.edge = static_cast<std::size_t>(countFrom(ls[k].at("edge"), g + ".edge"));
    const std::size_t edges = scene.body(l.body).reference().size();
    if (l.edge >= edges)
      throw inputError(g, ".edge: ", l.edge, " is not an edge of body ", l.body, " (", edges,
                       " edges)");
    l.t = numberFrom(ls[k].at("t"), g + ".t");
    if (!(l.t >= 0 && l.t <= 1)) throw inputError(g, ".t: must be in [0, 1] (got ", l.t, ")");
    const Json& force = ls[k].at("force");
    if (!force.is_array() || force.size() != 2) throw inputError(g, ".force: must be [x, y]");
    l.force = Vec2(numberFrom(force[0], g + ".force.x"), numberFrom(force[1], g + ".force.y"));
    loads.push_back(l);
  }
  std::optional<CapillaryResult> result;
  if (!j.at("result").is_null()) {
    try {
      result = capillaryResultFromJson(j.at("result"));
    } catch (const InputError& e) {
      throw inputError(f, ".result.", e.what());
    }
    if (result->bodies.size() != scene.bodies().size())
      throw inputError(f, ".result.bodies: ", result->bodies.size(), " in the checkpoint, ",
                       scene.bodies().size(), " in the scene");
  }
  if (result.has_value() != (updates > 0))
    throw inputError(f, ".result: ", result ? "present" : "absent", " after ", updates, " solves");
  if (!apply) return;
  c.radius = radius, c.suction = suction, c.waterArea = waterArea;
  c.restore(std::move(result), std::move(loads), lastUpdate, updates);
}

// Reads one body's state into b; with apply = false only checks (nothing changes).
void restoreBody(const Json& j, Body& b, bool apply) {
  const std::string f = "bodies[" + std::to_string(b.id) + "]";
  const std::string kind = j.at("kind").get<std::string>();
  if (kind != (b.isDeformable() ? "deformable" : "rigid"))
    throw inputError(f, ".kind: the checkpoint has a ", kind, " body here");
  const long vertices = countFrom(j.at("vertices"), f + ".vertices");
  if (static_cast<std::size_t>(vertices) != b.reference().size())
    throw inputError(f, ".vertices: ", vertices, " in the checkpoint, ",
                     b.reference().size(), " in the scene");
  const bool fixed = j.at("fixed").get<bool>();
  if (b.isDeformable()) {
    const std::size_t patches = b.grain().cover.patches().size();
    const long saved = countFrom(j.at("patches"), f + ".patches");
    if (static_cast<std::size_t>(saved) != patches)
      throw inputError(f, ".patches: ", saved, " in the checkpoint, ",
                       patches, " in the scene (same mesh spacing?)");
    const Eigen::VectorXd mass = vectorFrom(j.at("mass"), 2 * patches, f + ".mass");
    // The true mass of the same grain elsewhere differs by round-off.
    for (Eigen::Index i = 0; i < mass.size(); ++i)
      if (!(mass[i] >= b.trueMass()[i] * (1 - 1e-12)))
        throw inputError(f, ".mass[", i, "]: ", exactly(mass[i]), " is below the true mass ",
                         exactly(b.trueMass()[i]));
    const Eigen::VectorXd u = vectorFrom(j.at("u"), 2 * patches, f + ".u");
    const Eigen::VectorXd v = vectorFrom(j.at("v"), 2 * patches, f + ".v");
    const Real damping = numberFrom(j.at("dampingDissipation"), f + ".dampingDissipation");
    const Real time = numberFrom(j.at("time"), f + ".time");
    if (time < 0) throw inputError(f, ".time: must be >= 0 (got ", time, " s)");
    const auto steps = static_cast<std::size_t>(countFrom(j.at("steps"), f + ".steps"));
    const bool mid = j.at("midStep").get<bool>();
    if (!apply) return;
    b.setInertia(mass);
    b.setFixed(fixed);
    GrainState& s = b.grain().state;
    s.u = u, s.v = v, s.dampingDissipation = damping, s.time = time, s.steps = steps;
    s.midStep = mid;
    s.forcesCurrent = false;
  } else {
    RigidState r = b.rigid();
    r.position = vec2From(j.at("position"), f + ".position");
    r.angle = numberFrom(j.at("angle"), f + ".angle");
    r.velocity = vec2From(j.at("velocity"), f + ".velocity");
    r.angularVelocity = numberFrom(j.at("angularVelocity"), f + ".angularVelocity");
    r.blocked = static_cast<unsigned>(countFrom(j.at("blocked"), f + ".blocked"));
    if (r.blocked & ~kBlockAll) throw inputError(f, ".blocked: bad mask ", r.blocked);
    r.appliedForce = vec2From(j.at("appliedForce"), f + ".appliedForce");
    r.appliedTorque = numberFrom(j.at("appliedTorque"), f + ".appliedTorque");
    r.dampingDissipation = numberFrom(j.at("dampingDissipation"), f + ".dampingDissipation");
    r.steps = countFrom(j.at("steps"), f + ".steps");
    const Real scale = numberFrom(j.at("massScale"), f + ".massScale");
    if (!(scale >= 1)) throw inputError(f, ".massScale: must be >= 1 (got ", scale, ")");
    if (!apply) return;
    b.setMassScale(scale);
    const Real mass = b.rigid().mass, inertia = b.rigid().inertia;
    b.rigid() = r;
    b.rigid().mass = mass, b.rigid().inertia = inertia;
    (void)fixed;  // a rigid body's fixedness is its blocked mask
  }
  b.updateBoundary();
}

void restoreEngine(const Json& j, Engine& e, std::size_t index, const Scene& scene, bool apply) {
  const std::string f = "engines[" + std::to_string(index) + "]";
  if (j.at("class").get<std::string>() != e.className())
    throw inputError(f, ".class: ", j.at("class").get<std::string>(), " in the checkpoint, ",
                     e.className(), " in the scene");
  if (auto* c = dynamic_cast<CapillaryEngine*>(&e))
    restoreCapillary(j.at("capillary"), *c, scene, f + ".capillary", apply);
  if (auto* p = dynamic_cast<PeriodicEngine*>(&e)) {
    const Json& q = j.at("periodic");
    const long iterLast = countFrom(q.at("iterLast"), f + ".periodic.iterLast", -1);
    const long nDone = countFrom(q.at("nDone"), f + ".periodic.nDone");
    const Real virtLast = numberFrom(q.at("virtLast"), f + ".periodic.virtLast");
    if (apply) p->iterLast = iterLast, p->virtLast = virtLast, p->nDone = nDone;
  }
  if (auto* n = dynamic_cast<NmmIntegrator*>(&e)) {
    const Json& q = j.at("fire");
    FireState fire;
    fire.alpha = numberFrom(q.at("alpha"), f + ".fire.alpha");
    fire.positiveSteps = countFrom(q.at("positiveSteps"), f + ".fire.positiveSteps");
    fire.stops = countFrom(q.at("stops"), f + ".fire.stops");
    if (apply) n->fireState = fire;
  }
  if (auto* loop = dynamic_cast<InteractionLoop*>(&e)) {
    std::map<ContactKey, ShearHistory> histories;
    const Json& contacts = j.at("contacts");
    for (std::size_t n = 0; n < contacts.size(); ++n) {
      const Json& c = contacts[n];
      const std::string g = f + ".contacts[" + std::to_string(n) + "]";
      if (!c.is_array() || c.size() != 9) throw inputError(g, ": must hold 9 values");
      // {vertex body, vertex, edge body, edge}: ids of the scene, indices of their boundaries.
      ContactKey k;
      k.vertexBody = bodyFrom(c[0], g + "[0]", scene);
      k.edgeBody = bodyFrom(c[2], g + "[2]", scene);
      k.vertexIndex = static_cast<int>(countFrom(c[1], g + "[1]"));
      k.edgeIndex = static_cast<int>(countFrom(c[3], g + "[3]"));
      for (auto [body, index, at] : {std::tuple(k.vertexBody, k.vertexIndex, 1),
                                     std::tuple(k.edgeBody, k.edgeIndex, 3)})
        if (static_cast<std::size_t>(index) >= scene.body(body).reference().size())
          throw inputError(g, "[", at, "]: ", index, " is not a vertex of body ", body, " (",
                           scene.body(body).reference().size(), " vertices)");
      ShearHistory h;
      h.shearForce = numberFrom(c[4], g + "[4]");
      h.tangentialPosition = numberFrom(c[5], g + "[5]");
      h.slip = numberFrom(c[6], g + "[6]");
      h.slipWork = numberFrom(c[7], g + "[7]");
      const long state = countFrom(c[8], g + "[8]");
      if (state != 1 && state != 2)
        throw inputError(g, "[8]: must be 1 (locked) or 2 (sliding) (got ", state, ")");
      h.state = state == 2 ? ContactState::Sliding : ContactState::Locked;
      histories[k] = h;
    }
    const Real slipWork = numberFrom(j.at("slipWork"), f + ".slipWork");
    if (j.contains("bridges") != static_cast<bool>(loop->pendularLaw))
      throw inputError(f, ".bridges: pendular law ", j.contains("bridges") ? "present" : "absent",
                       " in the checkpoint, ", loop->pendularLaw ? "present" : "absent",
                       " in the scene");
    std::set<std::pair<int, int>> bridges;
    if (loop->pendularLaw)
      for (const Json& p : j.at("bridges")) {
        if (!p.is_array() || p.size() != 2) throw inputError(f, ".bridges: entries of 2 ids");
        bridges.insert({bodyFrom(p[0], f + ".bridges", scene), bodyFrom(p[1], f + ".bridges", scene)});
      }
    if (apply) loop->penaltyLaw().restore(histories, slipWork);
    if (apply && loop->pendularLaw) loop->pendularLaw->restoreBridges(bridges);
  }
}

Json sceneJson(const Scene& scene) {
  Json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  doc["time"] = scene.time;
  doc["iter"] = scene.iter;
  doc["dt"] = scene.timeStepFixed() ? scene.timeStep() : 0.0;
  const EnergyTracker& e = scene.energy;
  doc["energy"] = {{"kinetic", e.kinetic},          {"elastic", e.elastic},
                   {"contact", e.contact},          {"gravity", e.gravity},
                   {"damping", e.damping},          {"friction", e.friction},
                   {"boundaryWork", e.boundaryWork}};
  doc["unbalancedForce"] = scene.unbalancedForce;
  doc["bodies"] = Json::array();
  for (const auto& b : scene.bodies()) doc["bodies"].push_back(bodyJson(*b));
  doc["engines"] = Json::array();
  for (std::size_t i = 0; i < scene.engines.size(); ++i)
    doc["engines"].push_back(engineJson(*scene.engines[i], i));
  return doc;
}

void restore(const Json& doc, Scene& scene, bool apply) {
  if (doc.value("format", "") != kFormat || doc.value("version", 0) != kVersion)
    throw inputError("format: not a ", kFormat, " version ", kVersion, " file");
  const Json& bodies = doc.at("bodies");
  if (bodies.size() != scene.bodies().size())
    throw inputError("bodies: ", bodies.size(), " in the checkpoint, ", scene.bodies().size(),
                     " in the scene");
  const Json& engines = doc.at("engines");
  if (engines.size() != scene.engines.size())
    throw inputError("engines: ", engines.size(), " in the checkpoint, ", scene.engines.size(),
                     " in the scene");
  for (std::size_t i = 0; i < bodies.size(); ++i) restoreBody(bodies[i], *scene.bodies()[i], apply);
  for (std::size_t i = 0; i < engines.size(); ++i)
    restoreEngine(engines[i], *scene.engines[i], i, scene, apply);
  const Real time = numberFrom(doc.at("time"), "time"), dt = numberFrom(doc.at("dt"), "dt");
  if (time < 0) throw inputError("time: must be >= 0 (got ", time, " s)");
  if (dt < 0) throw inputError("dt: must be >= 0 (got ", dt, " s; 0 = automatic)");
  const long iter = countFrom(doc.at("iter"), "iter");
  const Json& e = doc.at("energy");
  EnergyTracker en;
  en.kinetic = numberFrom(e.at("kinetic"), "energy.kinetic");
  en.elastic = numberFrom(e.at("elastic"), "energy.elastic");
  en.contact = numberFrom(e.at("contact"), "energy.contact");
  en.gravity = numberFrom(e.at("gravity"), "energy.gravity");
  en.damping = numberFrom(e.at("damping"), "energy.damping");
  en.friction = numberFrom(e.at("friction"), "energy.friction");
  en.boundaryWork = numberFrom(e.at("boundaryWork"), "energy.boundaryWork");
  const Real unbalanced = numberFrom(doc.at("unbalancedForce"), "unbalancedForce");
  if (!apply) return;
  scene.time = time;
  scene.iter = iter;
  scene.energy = en;
  scene.unbalancedForce = unbalanced;
  scene.setTimeStep(dt);
}

}  // namespace

void saveCheckpoint(const Scene& scene, const std::string& path) {
  writeFileAtomic(path, sceneJson(scene).dump());
}

void loadCheckpoint(Scene& scene, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw inputError("path: cannot read checkpoint '", path, "'");
  Json doc;
  try {
    doc = Json::parse(in, nestingLimit("path: '" + path + "'"));
    restore(doc, scene, false);
  } catch (const Json::exception& e) {
    throw inputError("path: '", path, "' is not a valid checkpoint (", e.what(), ")");
  }
  // What the checking pass cannot see (a dt above the critical step of the masses being loaded)
  // fails while applying: then the scene goes back to its state before the load. A scene whose
  // state cannot be written (not finite) is loaded without that way back.
  std::optional<Json> previous;
  try {
    previous = sceneJson(scene);
  } catch (const InputError&) {
  }
  try {
    restore(doc, scene, true);
  } catch (const InputError&) {
    if (previous) restore(*previous, scene, true);
    throw;
  }
}

}  // namespace capnmm
