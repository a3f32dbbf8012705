// SPDX-License-Identifier: MIT
// bindings.hpp: pieces shared by the pybind11 binding files of the _capnmm module.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "contact/vertex_edge_geom.hpp"
#include "core/math.hpp"

namespace capnmm::python {

namespace py = pybind11;

/// An (N, 2) float array (or anything numpy converts to one) as points; throws InputError
/// (ValueError in Python) naming `field` if the shape is wrong.
std::vector<Vec2> pointsFromArray(const py::object& points, const std::string& field);
/// Points as a new (N, 2) float64 array.
py::array_t<double> pointsToArray(const std::vector<Vec2>& points);
/// A 2-vector as a new (2,) float64 array.
py::array_t<double> vecToArray(const Vec2& v);

/// A vertex-edge contact as a dict (kind as 'AngleEdge', 'AngleAngle' or 'EdgeEdge', bodies,
/// indices, vertex, point, normal, tangent, gap, t, tangentialPosition, edgeLength, length).
py::dict contactToDict(const VertexEdgeGeom& g);

void bindGeometry(py::module_& m);
void bindCapillary(py::module_& m);
void bindCover(py::module_& m);
void bindScene(py::module_& m);
void bindSkeleton(py::module_& m);

}  // namespace capnmm::python
