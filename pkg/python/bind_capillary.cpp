// SPDX-License-Identifier: MIT
// bind_capillary.cpp: CapillaryBody, CapillaryOptions, CapillarySolver and the result types.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "capillary/capillary_solver.hpp"
#include "capillary/centre_trajectory.hpp"
#include "core/errors.hpp"
#include "io/json_io.hpp"

namespace capnmm::python {

namespace {

template <class Get>
py::array_t<double> perBody(const CapillaryResult& r, Get get) {
  py::array_t<double> a(static_cast<py::ssize_t>(r.bodies.size()));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    w(static_cast<py::ssize_t>(i)) = get(r.bodies[i]);
  return a;
}

template <class Get>
py::array_t<double> perBodyVec(const CapillaryResult& r, Get get) {
  std::vector<Vec2> v;
  v.reserve(r.bodies.size());
  for (const auto& b : r.bodies) v.push_back(get(b));
  return pointsToArray(v);
}

py::object optionalToPy(const std::optional<Real>& x) {
  return x ? py::object(py::float_(*x)) : py::object(py::none());
}

// Inputs of the CT helpers, checked like the solver's (InputError -> ValueError).
void checkCtInputs(Real radius, Real theta, Real arcStep) {
  if (!(std::isfinite(radius) && radius > 0))
    throw inputError("radius: must be a finite positive number (got ", radius, ")");
  if (!(theta >= 0 && theta <= kPi))
    throw inputError("theta: must be in [0, pi] rad (got ", theta, ")");
  if (!(arcStep > 0 && arcStep <= 0.5))
    throw inputError("arcStep: must be in (0, 0.5] rad (got ", arcStep, ")");
}

CtVariant ctVariant(bool clockwise) {
  return clockwise ? CtVariant::Clockwise : CtVariant::Anticlockwise;
}

// One CT piece as a dict; arcs sampled (ends included) at most `arcStep` apart in angle.
py::dict ctPieceToDict(const CtPiece& p, Real arcStep) {
  py::dict d;
  d["arc"] = p.isArc;
  d["index"] = p.index;
  std::vector<Vec2> points;
  if (p.isArc) {
    const int n = std::max(1, static_cast<int>(std::ceil(p.arc.sweep / arcStep)));
    for (int k = 0; k <= n; ++k) points.push_back(p.arc.pointAt(p.arc.start + p.arc.sweep * k / n));
    d["centre"] = vecToArray(p.arc.centre);
    d["start"] = p.arc.start;
    d["sweep"] = p.arc.sweep;
  } else {
    points = {p.a, p.b};
    d["shift"] = vecToArray(p.shift);
  }
  d["points"] = pointsToArray(points);
  return d;
}

void bindCentreTrajectory(py::module_& m) {
  m.def(
      "centreTrajectory",
      [](const py::object& vertices, Real radius, Real theta, bool clockwise, Real arcStep) {
        checkCtInputs(radius, theta, arcStep);
        const ConvexPolygon shape(pointsFromArray(vertices, "vertices"), "vertices");
        py::list out;
        for (const CtPiece& p : centreTrajectory(shape, radius, theta, ctVariant(clockwise)))
          out.append(ctPieceToDict(p, arcStep));
        return out;
      },
      py::arg("vertices"), py::arg("radius"), py::arg("theta"), py::arg("clockwise"),
      py::arg("arcStep") = 0.02,
      "Centre trajectory (capnmm::centreTrajectory) of a convex polygon for meniscus radius r "
      "[m] and contact angle theta [rad]; clockwise=True is the s = -1 variant. Returns the "
      "pieces in order (edge 0, vertex 1, edge 1, ...) as dicts: 'arc' (bool), 'index' (edge i: "
      "vertex i -> i+1; arc: vertex index, of the anticlockwise vertex order), 'points' ((N, 2): "
      "segment ends, or arc samples with ends); segments add 'shift' (centre - contact point), "
      "arcs 'centre', 'start', 'sweep' (anticlockwise) [rad].");
  m.def(
      "centreTrajectoryCrossings",
      [](const py::object& verticesFirst, Real thetaFirst, const py::object& verticesSecond,
         Real thetaSecond, Real radius) {
        checkCtInputs(radius, thetaFirst, 0.5);
        checkCtInputs(radius, thetaSecond, 0.5);
        const ConvexPolygon first(pointsFromArray(verticesFirst, "verticesFirst"), "verticesFirst");
        const ConvexPolygon second(pointsFromArray(verticesSecond, "verticesSecond"),
                                   "verticesSecond");
        const auto cw = centreTrajectory(first, radius, thetaFirst, CtVariant::Clockwise);
        const auto ccw = centreTrajectory(second, radius, thetaSecond, CtVariant::Anticlockwise);
        // The same length tolerance as MeniscusSearch::find (1e-10 of the pair's extent).
        Aabb box = first.aabb();
        box.include(second.aabb());
        py::list out;
        for (const CtCrossing& c : crossings(cw, ccw, 1e-10 * (box.hi - box.lo).norm())) {
          py::dict d;
          d["centre"] = vecToArray(c.centre);
          d["pointFirst"] = vecToArray(c.pointFirst);
          d["pointSecond"] = vecToArray(c.pointSecond);
          d["pieceFirst"] = c.pieceFirst;
          d["pieceSecond"] = c.pieceSecond;
          out.append(d);
        }
        return out;
      },
      py::arg("verticesFirst"), py::arg("thetaFirst"), py::arg("verticesSecond"),
      py::arg("thetaSecond"), py::arg("radius"),
      "Crossings (capnmm::crossings) of the clockwise CT of the first polygon with the "
      "anticlockwise CT of the second: candidate meniscus centres, before the concavity and "
      "blocking tests. Dicts with 'centre', 'pointFirst', 'pointSecond' ((2,) arrays [m]) and "
      "'pieceFirst', 'pieceSecond' (indices into centreTrajectory's list).");
}

void bindResults(py::module_& m) {
  py::class_<WaterPolygon>(m, "WaterPolygon", "A water region: outer ring and holes [m].")
      .def_property_readonly(
          "outer", [](const WaterPolygon& w) { return pointsToArray(w.outer); },
          "(N, 2) anticlockwise ring")
      .def_property_readonly(
          "holes",
          [](const WaterPolygon& w) {
            py::list holes;
            for (const auto& h : w.holes) holes.append(pointsToArray(h));
            return holes;
          },
          "list of (M, 2) clockwise rings")
      .def("__repr__", [](const WaterPolygon& w) {
        std::ostringstream os;
        os << "WaterPolygon(" << w.outer.size() << " vertices, " << w.holes.size() << " holes)";
        return os.str();
      });

  py::class_<MeniscusResult>(m, "MeniscusResult",
                             "A meniscus: circular arc of the common radius between two bodies.")
      .def_property_readonly("centre", [](const MeniscusResult& x) { return vecToArray(x.centre); })
      .def_property_readonly("point1", [](const MeniscusResult& x) { return vecToArray(x.point1); })
      .def_property_readonly("point2", [](const MeniscusResult& x) { return vecToArray(x.point2); })
      .def_readonly("body1", &MeniscusResult::body1)
      .def_readonly("body2", &MeniscusResult::body2)
      .def_readonly("sweep", &MeniscusResult::sweep, "arc angle, clockwise about the centre [rad]")
      .def("__repr__", [](const MeniscusResult& x) {
        std::ostringstream os;
        os << "MeniscusResult(body1=" << x.body1 << ", body2=" << x.body2 << ", sweep=" << x.sweep
           << ")";
        return os.str();
      });

  py::class_<BodyCapillaryResult>(m, "BodyCapillaryResult", "Per-body capillary results (SI).")
      .def_readonly("wettedLength", &BodyCapillaryResult::wettedLength)
      .def_readonly("perimeter", &BodyCapillaryResult::perimeter)
      .def_property_readonly("force",
                             [](const BodyCapillaryResult& b) { return vecToArray(b.force); })
      .def_property_readonly(
          "forceSuction", [](const BodyCapillaryResult& b) { return vecToArray(b.forceSuction); })
      .def_property_readonly(
          "forceTension", [](const BodyCapillaryResult& b) { return vecToArray(b.forceTension); })
      .def_readonly("torque", &BodyCapillaryResult::torque)
      .def_readonly("nContactLines", &BodyCapillaryResult::nContactLines);

  py::class_<CapillaryLoad>(m, "CapillaryLoad",
                            "One capillary force on a body, where it acts (suction resultant of a "
                            "wetted piece at its middle, or tension at a contact line).")
      .def_readonly("body", &CapillaryLoad::body, "body index")
      .def_property_readonly(
          "point", [](const CapillaryLoad& l) { return vecToArray(l.point); }, "where it acts [m]")
      .def_property_readonly(
          "force", [](const CapillaryLoad& l) { return vecToArray(l.force); }, "[N/m]");

  py::class_<ForceBalance>(m, "ForceBalance",
                           "Newton's third law of the water's forces, measured (doc/theory.md §6).")
      .def_property_readonly(
          "netForce", [](const ForceBalance& b) { return vecToArray(b.netForce); },
          "sum of the capillary forces on all bodies [N/m]")
      .def_readonly("netTorque", &ForceBalance::netTorque,
                    "sum of their torques about the centre of the bodies' box [N m/m]")
      .def_readonly("relativeForce", &ForceBalance::relativeForce,
                    "|netForce| / largest body force [-]")
      .def_readonly("relativeTorque", &ForceBalance::relativeTorque,
                    "|netTorque| / (largest body force x median body size) [-]")
      .def_readonly("closedChains", &ForceBalance::closedChains,
                    "free water boundary pieces that are no meniscus of radius r, closed by "
                    "forces at their contact lines [-]")
      .def_readonly("closureForce", &ForceBalance::closureForce,
                    "largest change those closing forces made at a contact line / largest body "
                    "force [-]")
      .def("__repr__", [](const ForceBalance& b) {
        std::ostringstream os;
        os << "ForceBalance(relativeForce=" << b.relativeForce
           << ", relativeTorque=" << b.relativeTorque << ", closedChains=" << b.closedChains
           << ", closureForce=" << b.closureForce << ")";
        return os.str();
      });

  py::class_<CapillaryResult>(m, "CapillaryResult", "What a capillary solve returns (SI units).")
      .def_readonly("radius", &CapillaryResult::radius, "meniscus radius r [m]")
      .def_readonly("suction", &CapillaryResult::suction, "matric suction Sm [Pa]")
      .def_readonly("waterArea", &CapillaryResult::waterArea, "[m^2]")
      .def_property_readonly(
          "poreArea", [](const CapillaryResult& r) { return optionalToPy(r.poreArea); },
          "[m^2] or None")
      .def_property_readonly(
          "saturation", [](const CapillaryResult& r) { return optionalToPy(r.saturation); },
          "Sr [-] or None")
      .def_readonly("nMenisci", &CapillaryResult::nMenisci)
      .def_readonly("chi", &CapillaryResult::chi)
      .def_readonly("iterations", &CapillaryResult::iterations)
      .def_readonly("areaMatched", &CapillaryResult::areaMatched)
      .def_readonly("bodies", &CapillaryResult::bodies, "list of BodyCapillaryResult")
      .def_readonly("menisci", &CapillaryResult::menisci, "list of MeniscusResult")
      .def_readonly("water", &CapillaryResult::water, "list of WaterPolygon")
      .def_readonly("loads", &CapillaryResult::loads,
                    "list of CapillaryLoad: every force of the water, where it acts")
      .def_readonly("balance", &CapillaryResult::balance,
                    "ForceBalance: net force and torque of the water on all bodies")
      // Per-body columns as numpy arrays.
      .def_property_readonly("wettedLength",
                             [](const CapillaryResult& r) {
                               return perBody(r, [](const auto& b) { return b.wettedLength; });
                             })
      .def_property_readonly("perimeter",
                             [](const CapillaryResult& r) {
                               return perBody(r, [](const auto& b) { return b.perimeter; });
                             })
      .def_property_readonly("torque",
                             [](const CapillaryResult& r) {
                               return perBody(r, [](const auto& b) { return b.torque; });
                             })
      .def_property_readonly("nContactLines",
                             [](const CapillaryResult& r) {
                               py::array_t<int> a(static_cast<py::ssize_t>(r.bodies.size()));
                               for (std::size_t i = 0; i < r.bodies.size(); ++i)
                                 a.mutable_at(static_cast<py::ssize_t>(i)) =
                                     r.bodies[i].nContactLines;
                               return a;
                             })
      .def_property_readonly("force",
                             [](const CapillaryResult& r) {
                               return perBodyVec(r, [](const auto& b) { return b.force; });
                             })
      .def_property_readonly("forceSuction",
                             [](const CapillaryResult& r) {
                               return perBodyVec(r, [](const auto& b) { return b.forceSuction; });
                             })
      .def_property_readonly("forceTension",
                             [](const CapillaryResult& r) {
                               return perBodyVec(r, [](const auto& b) { return b.forceTension; });
                             })
      .def(
          "toJson", [](const CapillaryResult& r) { return capillaryResultToJson(r).dump(2); },
          "The result as the CLI writes it (JSON text).")
      .def("__repr__", [](const CapillaryResult& r) {
        std::ostringstream os;
        os << "CapillaryResult(radius=" << r.radius << ", suction=" << r.suction
           << ", waterArea=" << r.waterArea << ", nMenisci=" << r.nMenisci << ", chi=" << r.chi
           << ")";
        return os.str();
      });
}

}  // namespace

void bindCapillary(py::module_& m) {
  py::class_<CapillaryBody>(m, "CapillaryBody", "A convex body with its contact angle.")
      .def(py::init([](const ConvexPolygon& shape, Real contactAngle, bool wall) {
             return CapillaryBody{shape, contactAngle, wall};
           }),
           py::arg("shape"), py::arg("contactAngle") = 0.0, py::arg("wall") = false,
           "contactAngle in radians, [0, pi]; walls are excluded from chi.")
      .def_readwrite("shape", &CapillaryBody::shape)
      .def_readwrite("contactAngle", &CapillaryBody::contactAngle, "[rad]")
      .def_readwrite("wall", &CapillaryBody::wall);

  py::class_<CapillaryOptions>(m, "CapillaryOptions", "Options shared by every solve (SI units).")
      .def(
          py::init([](Real surfaceTension, std::optional<Real> poreArea, const py::object& domain) {
            CapillaryOptions o;
            o.surfaceTension = surfaceTension;
            o.poreArea = poreArea;
            if (!domain.is_none()) o.domain = pointsFromArray(domain, "domain");
            return o;
          }),
          py::arg("surfaceTension") = CapillaryOptions{}.surfaceTension,
          py::arg("poreArea") = py::none(), py::arg("domain") = py::none())
      .def_readwrite("surfaceTension", &CapillaryOptions::surfaceTension, "Ts [N/m]")
      .def_readwrite("poreArea", &CapillaryOptions::poreArea, "[m^2] or None")
      .def_readwrite("contactTolerance", &CapillaryOptions::contactTolerance,
                     "bodies closer than this touch: no water film between them [m]")
      .def_property(
          "domain",
          [](const CapillaryOptions& o) -> py::object {
            return o.domain ? py::object(pointsToArray(*o.domain)) : py::object(py::none());
          },
          [](CapillaryOptions& o, const py::object& d) {
            if (d.is_none())
              o.domain.reset();
            else
              o.domain = pointsFromArray(d, "domain");
          },
          "(N, 2) ring or None")
      .def_readwrite("maxOverlap", &CapillaryOptions::maxOverlap)
      .def_readwrite("arcAngleStep", &CapillaryOptions::arcAngleStep, "[rad]")
      .def_readwrite("rootTolerance", &CapillaryOptions::rootTolerance);

  bindResults(m);
  bindCentreTrajectory(m);

  using Solver = CapillarySolver;
  py::class_<Solver>(m, "CapillarySolver", "Capillary water distribution for fixed bodies.")
      .def(py::init<std::vector<CapillaryBody>, CapillaryOptions>(), py::arg("bodies"),
           py::arg("options") = CapillaryOptions{})
      .def("solveRadius", &Solver::solveRadius, py::arg("radius"),
           py::call_guard<py::gil_scoped_release>(), "Water distribution at radius r [m].")
      .def("solveSuction", &Solver::solveSuction, py::arg("suction"),
           py::call_guard<py::gil_scoped_release>(), "Water distribution at suction Sm [Pa].")
      .def("solveWaterArea", &Solver::solveWaterArea, py::arg("waterArea"),
           py::arg("guessRadius") = py::none(), py::call_guard<py::gil_scoped_release>(),
           "Water distribution holding waterArea [m^2].")
      .def("waterAreaAt", &Solver::waterAreaAt, py::arg("radius"),
           py::call_guard<py::gil_scoped_release>(), "Water area at radius r [m^2].")
      .def_property_readonly("bodies", &Solver::bodies)
      .def_property_readonly("options", &Solver::options)
      .def_property_readonly("poreArea", &Solver::poreArea);
}

}  // namespace capnmm::python
