// SPDX-License-Identifier: MIT
// bind_scene.cpp: Scene, Body, the mechanical engines and contact functors (pkg/scene); thin,
// the Python layer (python/capnmm/scene.py, mechanics.py) checks inputs and keeps O.engines.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "integrator/corotational_forces.hpp"
#include "scene/AabbCollider.hpp"
#include "scene/CallbackEngine.hpp"
#include "scene/CapillaryEngine.hpp"
#include "scene/ForceResetter.hpp"
#include "scene/InteractionLoop.hpp"
#include "scene/NmmIntegrator.hpp"
#include "scene/VtkRecorder.hpp"
#include "scene/checkpoint.hpp"
#include "scene/scene.hpp"

namespace capnmm::python {

namespace {

// Changes one of e's FIRE constants, refusing (InputError by its name) a value out of range.
template <class Edit>
void setFire(NmmIntegrator& e, Edit edit) {
  FireParameters p = e.fire;
  edit(p);
  validate(p);
  e.fire = p;
}

Vec2 vecFrom(const py::object& value, const std::string& field) {
  const py::array_t<double> a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != 2)
    throw inputError(field, ": must be a pair of numbers (got ", std::string(py::str(value)), ")");
  const Vec2 v(a.at(0), a.at(1));
  if (!v.allFinite()) throw inputError(field, ": must be finite (got ", v.x(), ", ", v.y(), ")");
  return v;
}

ConvexPolygon polygonFrom(const py::object& vertices, const std::string& field) {
  return ConvexPolygon(pointsFromArray(vertices, field), field);
}

// Patch displacements or velocities of a grain as a (P, 2) array.
py::array_t<double> patchArray(const Eigen::VectorXd& dofs) {
  std::vector<Vec2> p(static_cast<std::size_t>(dofs.size() / 2));
  for (std::size_t k = 0; k < p.size(); ++k)
    p[k] = Vec2(dofs[static_cast<Eigen::Index>(2 * k)], dofs[static_cast<Eigen::Index>(2 * k + 1)]);
  return pointsToArray(p);
}

Eigen::VectorXd dofsFrom(const py::object& value, std::size_t patches, const std::string& field) {
  const std::vector<Vec2> p = pointsFromArray(value, field);
  if (p.size() != patches)
    throw inputError(field, ": must have one row per patch (", patches, "), got ", p.size());
  Eigen::VectorXd d(static_cast<Eigen::Index>(2 * patches));
  for (std::size_t k = 0; k < patches; ++k) {
    if (!p[k].allFinite()) throw inputError(field, "[", k, "]: not finite");
    d.segment<2>(static_cast<Eigen::Index>(2 * k)) = p[k];
  }
  return d;
}

// Mass-weighted mean of a grain's patch vectors (centroid displacement or velocity).
Vec2 massMean(const GrainState& s, const Eigen::VectorXd& dofs) {
  Vec2 sum(0, 0);
  Real m = 0;
  for (Eigen::Index k = 0; k < dofs.size(); k += 2) {
    sum += s.mass[k] * Vec2(dofs[k], dofs[k + 1]);
    m += s.mass[k];
  }
  return sum / m;
}

// Area-weighted mean stress (xx, yy, xy) of a grain in the global frame [Pa].
py::array_t<double> meanStress(const DeformableGrain& g) {
  const auto r = elementResponses(g.cover, g.material, g.state.u);
  Voigt sum = Voigt::Zero();
  Real area = 0;
  for (std::size_t e = 0; e < r.size(); ++e) {
    const Real A = g.cover.elements()[e].area();
    sum += A * stressInGlobalFrame(r[e]);
    area += A;
  }
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = sum[i] / area;
  return a;
}

RigidState& rigidOf(Body& b, const char* field) {
  if (b.isDeformable())
    throw inputError(field, ": body ", b.id, " is a deformable grain (use its patch fields)");
  return b.rigid();
}

DeformableGrain& grainOf(Body& b, const char* field) {
  if (!b.isDeformable()) throw inputError(field, ": body ", b.id, " is rigid");
  return b.grain();
}

const char* stateName(ContactState s) {
  return s == ContactState::Open ? "open" : s == ContactState::Locked ? "locked" : "sliding";
}

void bindBody(py::module_& m) {
  py::class_<Body, std::shared_ptr<Body>>(m, "Body",
                                          "A deformable NMM grain or a rigid polygon (C++ core)")
      .def_static(
          "deformable",
          [](const py::object& vertices, Real young, Real poisson, Real density, bool planeStress,
             Real frictionAngle, Real cohesion, Real spacing) {
            GrainMat contact{young, frictionAngle, cohesion};
            const ElasticMaterial elastic(
                young, poisson, density,
                planeStress ? PlaneModel::PlaneStress : PlaneModel::PlaneStrain);
            return Body::deformable(polygonFrom(vertices, "vertices"), elastic, contact, spacing);
          },
          py::arg("vertices"), py::arg("young"), py::arg("poisson"), py::arg("density"),
          py::arg("planeStress"), py::arg("frictionAngle"), py::arg("cohesion"), py::arg("spacing"))
      .def_static(
          "rigid",
          [](const py::object& vertices, Real young, Real density, Real frictionAngle,
             Real cohesion, const std::string& blockedDOFs) {
            GrainMat contact{young, frictionAngle, cohesion};
            return Body::rigid(polygonFrom(vertices, "vertices"), density, contact,
                               parseBlockedDofs(blockedDOFs, "blockedDOFs"));
          },
          py::arg("vertices"), py::arg("young"), py::arg("density"), py::arg("frictionAngle"),
          py::arg("cohesion"), py::arg("blockedDOFs"))
      .def_readonly("id", &Body::id)
      .def_property_readonly("isDeformable", &Body::isDeformable)
      .def_property_readonly(
          "vertices", [](const Body& b) { return pointsToArray(b.current()); },
          "current boundary vertices, anticlockwise [m]")
      .def_property_readonly("referenceVertices",
                             [](const Body& b) { return pointsToArray(b.reference().vertices()); })
      .def("reshape",
           [](Body& b, const py::object& vertices) {
             if (b.isDeformable()) throw inputError("vertices: a deformable grain keeps its shape");
             b.reshape(polygonFrom(vertices, "vertices"));
           })
      .def_readwrite("contactAngle", &Body::contactAngle)
      .def_readwrite("wall", &Body::wall)
      .def_property("fixed", &Body::fixed, &Body::setFixed)
      .def_property_readonly("mass", &Body::mass, "true mass [kg/m]")
      .def_property("massScale", &Body::massScale, &Body::setMassScale)
      .def_property(
          "blockedDOFs",
          [](Body& b) { return blockedDofLetters(rigidOf(b, "blockedDOFs").blocked); },
          [](Body& b, const std::string& s) {
            rigidOf(b, "blockedDOFs").blocked = parseBlockedDofs(s, "blockedDOFs");
          })
      .def_property(
          "position", [](Body& b) { return vecToArray(rigidOf(b, "position").position); },
          [](Body& b, const py::object& v) {
            rigidOf(b, "position").position = vecFrom(v, "position");
            b.updateBoundary();
          })
      .def_property(
          "angle", [](Body& b) { return rigidOf(b, "angle").angle; },
          [](Body& b, Real a) {
            rigidOf(b, "angle").angle = a;
            b.updateBoundary();
          })
      .def_property(
          "velocity", [](Body& b) { return vecToArray(rigidOf(b, "velocity").velocity); },
          [](Body& b, const py::object& v) {
            rigidOf(b, "velocity").velocity = vecFrom(v, "velocity");
          })
      .def_property(
          "angularVelocity", [](Body& b) { return rigidOf(b, "angularVelocity").angularVelocity; },
          [](Body& b, Real w) { rigidOf(b, "angularVelocity").angularVelocity = w; })
      .def_property(
          "appliedForce",
          [](Body& b) { return vecToArray(rigidOf(b, "appliedForce").appliedForce); },
          [](Body& b, const py::object& v) {
            rigidOf(b, "appliedForce").appliedForce = vecFrom(v, "appliedForce");
          })
      .def_property(
          "appliedTorque", [](Body& b) { return rigidOf(b, "appliedTorque").appliedTorque; },
          [](Body& b, Real t) { rigidOf(b, "appliedTorque").appliedTorque = t; })
      .def_property_readonly(
          "force", [](Body& b) { return vecToArray(rigidOf(b, "force").force); },
          "this step's contact force on a rigid body [N/m]")
      .def_property_readonly("torque", [](Body& b) { return rigidOf(b, "torque").torque; })
      .def_property(
          "displacements", [](Body& b) { return patchArray(grainOf(b, "displacements").state.u); },
          [](Body& b, const py::object& v) {
            DeformableGrain& g = grainOf(b, "displacements");
            g.state.u = dofsFrom(v, g.cover.patches().size(), "displacements");
            g.state.forcesCurrent = false;
            b.updateBoundary();
          },
          "patch displacements, (P, 2) [m]")
      .def_property(
          "velocities", [](Body& b) { return patchArray(grainOf(b, "velocities").state.v); },
          [](Body& b, const py::object& v) {
            DeformableGrain& g = grainOf(b, "velocities");
            g.state.v = dofsFrom(v, g.cover.patches().size(), "velocities");
          },
          "patch velocities, (P, 2) [m/s]")
      .def_property_readonly(
          "patchPositions",
          [](Body& b) {
            std::vector<Vec2> p;
            for (const auto& patch : grainOf(b, "patchPositions").cover.patches())
              p.push_back(patch.position);
            return pointsToArray(p);
          })
      .def_property_readonly("centroidDisplacement",
                             [](Body& b) {
                               const GrainState& s = grainOf(b, "centroidDisplacement").state;
                               return vecToArray(massMean(s, s.u));
                             })
      .def_property_readonly("centroidVelocity",
                             [](Body& b) {
                               const GrainState& s = grainOf(b, "centroidVelocity").state;
                               return vecToArray(massMean(s, s.v));
                             })
      .def_property_readonly(
          "meanStress", [](Body& b) { return meanStress(grainOf(b, "meanStress")); },
          "area-weighted stress (xx, yy, xy), global frame [Pa]")
      .def_property_readonly(
          "patchCount", [](Body& b) { return grainOf(b, "patchCount").cover.patches().size(); })
      .def_property_readonly("elementCount", [](Body& b) {
        return grainOf(b, "elementCount").cover.elements().size();
      });
}

void bindFunctors(py::module_& m) {
  py::class_<Ig2_Polygon_Polygon_VertexEdgeGeom>(m, "Ig2_Polygon_Polygon_VertexEdgeGeom",
                                                 "narrow phase: vertex-edge contacts")
      .def(py::init<>())
      .def_readwrite("reach", &Ig2_Polygon_Polygon_VertexEdgeGeom::reach)
      .def_readwrite("parallelTolerance", &Ig2_Polygon_Polygon_VertexEdgeGeom::parallelTolerance)
      .def_readwrite("cornerTolerance", &Ig2_Polygon_Polygon_VertexEdgeGeom::cornerTolerance);
  py::class_<Ip2_GrainMat_GrainMat_ContactPhys>(m, "Ip2_GrainMat_GrainMat_ContactPhys",
                                                "contact stiffness and strength from materials")
      .def(py::init<>())
      .def_readwrite("beta", &Ip2_GrainMat_GrainMat_ContactPhys::beta)
      .def_readwrite("ksRatio", &Ip2_GrainMat_GrainMat_ContactPhys::ksRatio);
  py::class_<Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty>(
      m, "Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty", "penalty contact with Coulomb friction")
      .def(py::init<>())
      .def_property_readonly("totalSlipWork",
                             &Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty::totalSlipWork);
  using Pendular = Law2_VertexEdgeGeom_ContactPhys_PendularCapillary;
  py::class_<PendularBridge>(m, "PendularBridge", "one pendular liquid bridge of the last step")
      .def_readonly("body1", &PendularBridge::body1)
      .def_readonly("body2", &PendularBridge::body2)
      .def_readonly("gap", &PendularBridge::gap)
      .def_readonly("radius1", &PendularBridge::radius1)
      .def_readonly("radius2", &PendularBridge::radius2)
      .def_readonly("force", &PendularBridge::force)
      .def_readonly("ruptureGap", &PendularBridge::ruptureGap)
      .def_readonly("filling1", &PendularBridge::filling1)
      .def_readonly("filling2", &PendularBridge::filling2)
      .def_property_readonly("normal", [](const PendularBridge& b) { return vecToArray(b.normal); })
      .def_property_readonly("point1", [](const PendularBridge& b) { return vecToArray(b.point1); })
      .def_property_readonly("point2", [](const PendularBridge& b) { return vecToArray(b.point2); })
      .def_property_readonly("forceOnBody1",
                             [](const PendularBridge& b) { return vecToArray(b.forceOnBody1); });
  py::class_<Pendular, std::shared_ptr<Pendular>>(
      m, "Law2_VertexEdgeGeom_ContactPhys_PendularCapillary",
      "Coulomb penalty contacts plus one closed-form pendular bridge per body pair")
      .def(py::init<>())
      .def_readwrite("suction", &Pendular::suction)
      .def_readwrite("surfaceTension", &Pendular::surfaceTension)
      .def_property_readonly("meniscusRadius", &Pendular::meniscusRadius)
      .def_property_readonly("detectionReach", &Pendular::detectionReach)
      .def_property_readonly("totalSlipWork",
                             [](const Pendular& l) { return l.penalty.totalSlipWork(); })
      .def_property_readonly("bridges", &Pendular::bridges)
      .def_property_readonly("nBridges", [](const Pendular& l) { return l.bridges().size(); })
      .def_static("separation", [](const py::object& a, const py::object& b) {
        return Pendular::separation(pointsFromArray(a, "a"), pointsFromArray(b, "b"));
      });
  py::class_<PendularBridgeForce>(m, "PendularBridgeForce", "closed-form two-disk bridge")
      .def_readonly("valid", &PendularBridgeForce::valid)
      .def_readonly("force", &PendularBridgeForce::force)
      .def_readonly("height", &PendularBridgeForce::height)
      .def_readonly("filling1", &PendularBridgeForce::filling1)
      .def_readonly("filling2", &PendularBridgeForce::filling2)
      .def_readonly("ruptureGap", &PendularBridgeForce::ruptureGap);
  m.def("pendularBridge", &pendularBridge, py::arg("R1"), py::arg("R2"), py::arg("theta1"),
        py::arg("theta2"), py::arg("gap"), py::arg("r"), py::arg("Ts"));
}

void bindEngines(py::module_& m) {
  m.def("threads", &threads,
        "threads the engines' parallel loops use (OMP_NUM_THREADS, else the cores)");
  m.def("setThreads", &setThreads, py::arg("n"),
        "sets the threads of the parallel loops (results do not depend on it)");
  py::class_<Engine, std::shared_ptr<Engine>>(m, "Engine", "one stage of every step")
      .def_readwrite("dead", &Engine::dead)
      .def_readwrite("label", &Engine::label)
      .def_readwrite("execTime", &Engine::execTime,
                     "action() wall time while O.timingEnabled [ns] (set 0 to reset)")
      .def_readwrite("execCount", &Engine::execCount, "action() calls while O.timingEnabled")
      .def("__repr__", [](const Engine& e) { return "<" + e.className() + ">"; });
  py::class_<PeriodicEngine, Engine, std::shared_ptr<PeriodicEngine>>(m, "PeriodicEngine")
      .def_readwrite("iterPeriod", &PeriodicEngine::iterPeriod)
      .def_readwrite("virtPeriod", &PeriodicEngine::virtPeriod)
      .def_readwrite("initRun", &PeriodicEngine::initRun)
      .def_readwrite("nDo", &PeriodicEngine::nDo)
      .def_readonly("nDone", &PeriodicEngine::nDone);
  py::class_<ForceResetter, Engine, std::shared_ptr<ForceResetter>>(m, "ForceResetter")
      .def(py::init<>());
  py::class_<AabbCollider, Engine, std::shared_ptr<AabbCollider>>(m, "AabbCollider")
      .def(py::init<>())
      .def_readwrite("margin", &AabbCollider::margin)
      .def_readwrite("verletDistance", &AabbCollider::verletDistance)
      .def_property_readonly("searches", &AabbCollider::searches);
  py::class_<InteractionLoop, Engine, std::shared_ptr<InteractionLoop>>(m, "InteractionLoop")
      .def(py::init<>())
      .def_readwrite("geom", &InteractionLoop::geom)
      .def_readwrite("phys", &InteractionLoop::phys)
      .def_readwrite("law", &InteractionLoop::law)
      .def_readwrite("pendularLaw", &InteractionLoop::pendularLaw);
  py::class_<NmmIntegrator, Engine, std::shared_ptr<NmmIntegrator>>(m, "NmmIntegrator")
      .def(py::init<>())
      .def_property(
          "damping", [](const NmmIntegrator& e) { return e.damping.localDamping; },
          [](NmmIntegrator& e, Real a) { e.damping.localDamping = a; })
      .def_property(
          "viscousDamping", [](const NmmIntegrator& e) { return e.damping.viscousDamping; },
          [](NmmIntegrator& e, Real c) { e.damping.viscousDamping = c; })
      .def_property(
          "rigidModeDamping", [](const NmmIntegrator& e) { return e.damping.rigidModes; },
          [](NmmIntegrator& e, bool on) { e.damping.rigidModes = on; })
      .def_property(
          "fire", [](const NmmIntegrator& e) { return e.fire.enabled; },
          [](NmmIntegrator& e, bool on) { e.fire.enabled = on; })
      .def_property(
          "fireAlphaStart", [](const NmmIntegrator& e) { return e.fire.alphaStart; },
          [](NmmIntegrator& e, Real a) {
            setFire(e, [a](FireParameters& p) { p.alphaStart = a; });
          })
      .def_property(
          "fireAlphaShrink", [](const NmmIntegrator& e) { return e.fire.alphaShrink; },
          [](NmmIntegrator& e, Real a) {
            setFire(e, [a](FireParameters& p) { p.alphaShrink = a; });
          })
      .def_property(
          "fireDelay", [](const NmmIntegrator& e) { return e.fire.delay; },
          [](NmmIntegrator& e, long n) { setFire(e, [n](FireParameters& p) { p.delay = n; }); })
      .def_property_readonly("fireAlpha",
                             [](const NmmIntegrator& e) { return e.fireState.alpha; })
      .def_property_readonly("fireStops",
                             [](const NmmIntegrator& e) { return e.fireState.stops; });
  py::class_<CallbackEngine, PeriodicEngine, std::shared_ptr<CallbackEngine>>(m, "CallbackEngine")
      .def(py::init<>())
      .def("setCommand", [](CallbackEngine& e, py::object f) {
        // Called with no arguments (YADE's PyRunner); exceptions go back to O.run's caller.
        e.command = [f = std::move(f)](Scene&) { f(); };
      });
  py::class_<CapillaryEngine, Engine, std::shared_ptr<CapillaryEngine>>(
      m, "CapillaryEngine", "capillary water on the current bodies and its loads (C++ core)")
      .def(py::init<>())
      .def_readwrite("relativeContactTolerance", &CapillaryEngine::relativeContactTolerance)
      .def_readwrite("options", &CapillaryEngine::options)
      .def_readwrite("radius", &CapillaryEngine::radius)
      .def_readwrite("suction", &CapillaryEngine::suction)
      .def_readwrite("waterArea", &CapillaryEngine::waterArea)
      .def_readwrite("guessRadius", &CapillaryEngine::guessRadius)
      .def_readwrite("conserveWater", &CapillaryEngine::conserveWater)
      .def_readwrite("updatePeriod", &CapillaryEngine::updatePeriod)
      .def_property_readonly("updates", &CapillaryEngine::updates)
      .def_property_readonly("result", [](const CapillaryEngine& e) -> py::object {
        return e.result() ? py::cast(*e.result()) : py::none();
      });
  py::class_<VtkRecorder, PeriodicEngine, std::shared_ptr<VtkRecorder>>(m, "VtkRecorder")
      .def(py::init<>())
      .def_readwrite("fileName", &VtkRecorder::fileName);
}

py::dict energyDict(const EnergyTracker& e) {
  py::dict d;
  d["kinetic"] = e.kinetic;
  d["elastic"] = e.elastic;
  d["contact"] = e.contact;
  d["gravity"] = e.gravity;
  d["damping"] = e.damping;
  d["friction"] = e.friction;
  d["boundaryWork"] = e.boundaryWork;
  d["total"] = e.total();
  return d;
}

py::list contactList(const Scene& s) {
  py::list out;
  const InteractionContainer& ic = s.interactions;
  for (std::size_t k = 0; k < ic.geoms.size() && k < ic.forces.size(); ++k) {
    const VertexEdgeGeom& g = ic.geoms[k];
    const ContactForce& f = ic.forces[k];
    py::dict d = contactToDict(g);
    d["state"] = stateName(f.state);
    d["normalForce"] = f.normalForce;
    d["shearForce"] = f.shearForce;
    d["force"] = vecToArray(f.forceOnVertexBody);
    out.append(d);
  }
  return out;
}

}  // namespace

void bindScene(py::module_& m) {
  bindBody(m);
  bindFunctors(m);
  bindEngines(m);
  py::class_<Scene>(m, "Scene", "bodies, engines and clock of a simulation (C++ core of O)")
      .def(py::init<>())
      .def("addBody", &Scene::addBody)
      .def_property_readonly("bodies", &Scene::bodies)
      .def_readwrite("engines", &Scene::engines)
      .def("run", &Scene::run, py::arg("count"))
      .def("step", &Scene::step)
      .def("clear", &Scene::clear)
      .def_readwrite("time", &Scene::time)
      .def_readwrite("iter", &Scene::iter)
      .def_property("dt", &Scene::timeStep, &Scene::setTimeStep)
      .def_property_readonly("dtFixed", &Scene::timeStepFixed)
      .def("criticalTimeStep", &Scene::criticalTimeStep)
      .def("scaleDensityForTimeStep", &Scene::scaleDensityForTimeStep, py::arg("dt"))
      .def_readwrite("timeStepSafety", &Scene::timeStepSafety)
      .def_property(
          "gravity", [](const Scene& s) { return vecToArray(s.gravity); },
          [](Scene& s, const py::object& g) { s.gravity = vecFrom(g, "gravity"); })
      .def_readwrite("trackEnergy", &Scene::trackEnergy)
      .def_readwrite("timingEnabled", &Scene::timingEnabled)
      .def_property_readonly("energy", [](const Scene& s) { return energyDict(s.energy); })
      .def_readonly("unbalancedForce", &Scene::unbalancedForce)
      .def("saveCheckpoint", &saveCheckpoint, py::arg("path"))
      .def("loadCheckpoint", &loadCheckpoint, py::arg("path"))
      .def_property_readonly("contacts", &contactList,
                             "this step's contacts: list of dicts (bodies, kind, state, forces)");
}

}  // namespace capnmm::python
