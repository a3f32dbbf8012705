// SPDX-License-Identifier: MIT
// bind_skeleton.cpp: the grading (GrainSizeDistribution) and the skeleton generator.
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "core/errors.hpp"
#include "skeleton/grading.hpp"
#include "skeleton/skeleton_generator.hpp"

namespace capnmm::python {

namespace {

// The GrainSizeMeasure named `size` ('area', 'feret_max' or 'feret_min').
GrainSizeMeasure sizeMeasure(const std::string& size) {
  if (size == "area") return GrainSizeMeasure::Area;
  if (size == "feret_max") return GrainSizeMeasure::FeretMax;
  if (size == "feret_min") return GrainSizeMeasure::FeretMin;
  throw inputError("size: must be 'area', 'feret_max' or 'feret_min' (got '", size, "')");
}

}  // namespace

void bindSkeleton(py::module_& m) {
  py::class_<GrainSizeDistribution>(
      m, "GrainSizeDistribution",
      "Target grading: mass fraction passing against the grain size [m].")
      .def_static("logNormal", &GrainSizeDistribution::logNormal, py::arg("d50"), py::arg("cu"),
                  py::arg("truncation") = 2.0,
                  "Log-normal by mass with median d50 [m] and d60/d10 = cu, truncated at "
                  "`truncation` standard deviations.")
      .def_static("tabulated", &GrainSizeDistribution::tabulated, py::arg("sizes"),
                  py::arg("passing"),
                  "Passing curve: sizes [m] increasing, passing fractions from 0 to 1.")
      .def("sizeAtPassing", py::vectorize(&GrainSizeDistribution::sizeAtPassing), py::arg("p"),
           "Size [m] at mass fraction passing p.")
      .def("passingAtSize", py::vectorize(&GrainSizeDistribution::passingAtSize), py::arg("d"),
           "Mass fraction passing at size d [m].")
      .def_property_readonly("minSize", &GrainSizeDistribution::minSize, "[m]")
      .def_property_readonly("maxSize", &GrainSizeDistribution::maxSize, "[m]")
      .def_property_readonly("meanGrainArea", &GrainSizeDistribution::meanGrainArea,
                             "mean grain area by number [m^2]");

  py::class_<Skeleton>(m, "Skeleton", "A generated soil skeleton (see generateSkeleton).")
      .def_property_readonly(
          "grains",
          [](const Skeleton& s) {
            py::list out;
            for (const auto& g : s.grains) out.append(pointsToArray(g));
            return out;
          },
          "list of (N, 2) arrays, anticlockwise [m]")
      .def_readonly("sizes", &Skeleton::sizes, "grain sizes in the measure asked for [m]")
      .def_readonly("porosity", &Skeleton::porosity)
      .def_readonly("d10", &Skeleton::d10, "[m]")
      .def_readonly("d50", &Skeleton::d50, "[m]")
      .def_readonly("d60", &Skeleton::d60, "[m]")
      .def_property_readonly(
          "contacts",
          [](const Skeleton& s) {
            py::list out;
            for (const GrainContact& c : s.contacts)
              out.append(py::make_tuple(c.first, c.second, c.length));
            return out;
          },
          "touching pairs: list of (i, j, length [m]), i < j")
      .def_readonly("cellAreaError", &Skeleton::cellAreaError)
      .def_readonly("newtonIterations", &Skeleton::newtonIterations)
      .def_readonly("passes", &Skeleton::passes, "generations run to meet the grading");

  m.def(
      "generateSkeleton",
      [](const GrainSizeDistribution& grading, Real width, Real height, Real porosity,
         std::uint64_t seed, int relaxations, Real minEdge, const std::string& cut, int maxContacts,
         const std::string& size) {
        SkeletonOptions o;
        o.width = width, o.height = height, o.porosity = porosity, o.seed = seed;
        o.relaxations = relaxations, o.minEdge = minEdge, o.maxContacts = maxContacts;
        if (cut != "contact" && cut != "shrink")
          throw inputError("cut: must be 'contact' or 'shrink' (got '", cut, "')");
        o.cut = cut == "contact" ? GrainCut::Contact : GrainCut::Shrink;
        o.size = sizeMeasure(size);
        py::gil_scoped_release release;
        return generateSkeleton(grading, o);
      },
      py::arg("grading"), py::arg("width"), py::arg("height"), py::arg("porosity"),
      py::arg("seed") = 0, py::arg("relaxations") = 10, py::arg("minEdge") = 0.1,
      py::arg("cut") = "contact", py::arg("maxContacts") = 4, py::arg("size") = "area",
      "Random convex grains following `grading` in the box [0, width] x [0, height] [m] at the "
      "target porosity; deterministic for a seed. cut: 'contact' (chosen neighbours touch along "
      "their shared cell edge, the other edges move inward) or 'shrink' (cells scaled, gaps). "
      "size: the grain size the grading and the results refer to, 'area' (sqrt(4A/pi)), "
      "'feret_max' or 'feret_min' (largest, smallest caliper width). Raises ValueError naming a "
      "bad option.");
  m.def("sizeAtMassPassing", py::overload_cast<std::vector<Real>, Real>(&sizeAtMassPassing),
        py::arg("sizes"), py::arg("p"),
        "Size [m] at mass fraction passing p of grains of the given sizes (mass ~ d^2).");
}

}  // namespace capnmm::python
