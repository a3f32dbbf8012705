// SPDX-License-Identifier: MIT
// bind_capillary.cpp: CapillaryBody, CapillaryOptions, CapillarySolver and the result types.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "capillary/capillary_solver.hpp"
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
