// SPDX-License-Identifier: MIT
// bind_geometry.cpp: ConvexPolygon and friends; InputError -> ValueError.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "core/errors.hpp"
#include "geometry/convex_polygon.hpp"

namespace capnmm::python {

std::vector<Vec2> pointsFromArray(const py::object& points, const std::string& field) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) {
    std::string got = py::str(py::repr(points));
    if (got.size() > 60) got = got.substr(0, 57) + "...";
    throw inputError(field, ": must be an (N, 2) array of numbers (got ", got, ")");
  }
  if (a.ndim() != 2 || a.shape(1) != 2) {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw inputError(field, ": must be an (N, 2) array of points (got shape (", shape, "))");
  }
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out[static_cast<std::size_t>(i)] = Vec2(r(i, 0), r(i, 1));
  return out;
}

py::array_t<double> pointsToArray(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t(2)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x();
    w(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return a;
}

py::array_t<double> vecToArray(const Vec2& v) {
  py::array_t<double> a(2);
  a.mutable_at(0) = v.x();
  a.mutable_at(1) = v.y();
  return a;
}

void bindGeometry(py::module_& m) {
  // Every InputError (bad user input, message naming the field) becomes a ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<Aabb>(m, "Aabb", "Axis-aligned bounding box [m].")
      .def_property_readonly("lo", [](const Aabb& b) { return vecToArray(b.lo); })
      .def_property_readonly("hi", [](const Aabb& b) { return vecToArray(b.hi); })
      .def("__repr__", [](const Aabb& b) {
        std::ostringstream os;
        os << "Aabb(lo=(" << b.lo.x() << ", " << b.lo.y() << "), hi=(" << b.hi.x() << ", "
           << b.hi.y() << "))";
        return os.str();
      });

  py::class_<ConvexPolygon>(m, "ConvexPolygon",
                            "Validated convex polygon; vertices are stored anticlockwise [m].")
      .def(py::init([](const py::object& vertices, const std::string& label) {
             return ConvexPolygon(pointsFromArray(vertices, label + ".vertices"), label);
           }),
           py::arg("vertices"), py::arg("label") = "polygon",
           "vertices: (N, 2) array; either orientation; repeated/collinear vertices are dropped."
           " Raises ValueError naming `label` on bad input.")
      .def_property_readonly(
          "vertices", [](const ConvexPolygon& p) { return pointsToArray(p.vertices()); },
          "(N, 2) array, anticlockwise")
      .def_property_readonly(
          "normals",
          [](const ConvexPolygon& p) {
            std::vector<Vec2> n;
            for (std::size_t i = 0; i < p.size(); ++i) n.push_back(p.normal(i));
            return pointsToArray(n);
          },
          "(N, 2) outward unit normals; row i belongs to the edge from vertex i to i+1")
      .def_property_readonly("area", &ConvexPolygon::area, "[m^2]")
      .def_property_readonly("perimeter", &ConvexPolygon::perimeter, "[m]")
      .def_property_readonly(
          "centroid", [](const ConvexPolygon& p) { return vecToArray(p.centroid()); }, "(2,) [m]")
      .def_property_readonly("aabb", &ConvexPolygon::aabb)
      .def("__len__", &ConvexPolygon::size)
      .def("containsStrictly", &ConvexPolygon::containsStrictly, py::arg("point"),
           py::arg("tol") = 0.0, "True if point is inside, farther than tol from the boundary.")
      .def("signedDistance", &ConvexPolygon::signedDistance, py::arg("point"),
           "Negative inside, positive outside [m].")
      .def(
          "closestBoundaryPoint",
          [](const ConvexPolygon& p, const Vec2& q) {
            return vecToArray(p.closestBoundaryPoint(q));
          },
          py::arg("point"))
      .def("__repr__", [](const ConvexPolygon& p) {
        std::ostringstream os;
        os << "ConvexPolygon(" << p.size() << " vertices, area=" << p.area() << ")";
        return os.str();
      });

  m.def("intersectionArea", &intersectionArea, py::arg("a"), py::arg("b"),
        "Area of the intersection of two convex polygons [m^2].");
  m.def(
      "signedArea",
      [](const py::object& ring) { return signedArea(pointsFromArray(ring, "ring")); },
      py::arg("ring"), "Signed area of a closed ring, positive when anticlockwise [m^2].");
}

}  // namespace capnmm::python
