// SPDX-License-Identifier: MIT
// module.cpp: the _capnmm extension module (imported by the capnmm Python package).
#include "bindings.hpp"

#ifndef CAPNMM_VERSION
#define CAPNMM_VERSION "unknown"
#endif

PYBIND11_MODULE(_capnmm, m) {
  m.doc() = "capnmm C++ core: convex polygons and the capillary water solver (SI units)";
  m.attr("__version__") = CAPNMM_VERSION;
  capnmm::python::bindGeometry(m);
  capnmm::python::bindCapillary(m);
  capnmm::python::bindCover(m);
  capnmm::python::bindScene(m);
  capnmm::python::bindSkeleton(m);
}
