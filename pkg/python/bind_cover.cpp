// SPDX-License-Identifier: MIT
// bind_cover.cpp: read-only views of the NMM cover, the vertex-edge contacts and the time-step
// estimates of a grain (for the figures and tests of doc/theory.md §11); InputError -> ValueError.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>

#include "bindings.hpp"
#include "contact/Ig2_Polygon_Polygon_VertexEdgeGeom.hpp"
#include "core/errors.hpp"
#include "cover/cover_assembly.hpp"
#include "cover/physical_cover.hpp"
#include "integrator/critical_time_step.hpp"

namespace capnmm::python {

namespace {

// The mesh box: the grain's bounding box, or `box` given as [[lo.x, lo.y], [hi.x, hi.y]].
Aabb meshBox(const ConvexPolygon& grain, const py::object& box) {
  if (box.is_none()) return grain.aabb();
  const auto corners = pointsFromArray(box, "box");
  if (corners.size() != 2)
    throw inputError("box: must be [[lo.x, lo.y], [hi.x, hi.y]] (got ", corners.size(), " points)");
  return {corners[0], corners[1]};
}

template <std::size_t N>
py::array_t<std::int64_t> idsToArray(const std::array<std::size_t, N>& ids) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(N));
  for (std::size_t k = 0; k < N; ++k) a.mutable_at(k) = static_cast<std::int64_t>(ids[k]);
  return a;
}

py::array_t<std::int64_t> idsToArray(const std::vector<std::size_t>& ids) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(ids.size()));
  for (std::size_t k = 0; k < ids.size(); ++k) a.mutable_at(k) = static_cast<std::int64_t>(ids[k]);
  return a;
}

py::dict countsToDict(const CoverCounts& c) {
  py::dict d;
  d["physicalPatches"] = c.physicalPatches;
  d["manifoldElements"] = c.manifoldElements;
  return d;
}

PlaneModel planeModelFrom(const std::string& name) {
  if (name == "strain") return PlaneModel::PlaneStrain;
  if (name == "stress") return PlaneModel::PlaneStress;
  throw inputError("planeModel: must be 'strain' or 'stress' (got '", name, "')");
}

const char* kindName(ContactKind k) {
  switch (k) {
    case ContactKind::AngleEdge:
      return "AngleEdge";
    case ContactKind::AngleAngle:
      return "AngleAngle";
    case ContactKind::EdgeEdge:
      return "EdgeEdge";
  }
  return "?";
}

}  // namespace

py::dict contactToDict(const VertexEdgeGeom& g) {
  py::dict d;
  d["kind"] = kindName(g.kind);
  d["vertexBody"] = g.vertexBody;
  d["vertexIndex"] = g.vertexIndex;
  d["edgeBody"] = g.edgeBody;
  d["edgeIndex"] = g.edgeIndex;
  d["vertex"] = vecToArray(g.vertex);
  d["point"] = vecToArray(g.point);
  d["normal"] = vecToArray(g.normal);
  d["tangent"] = vecToArray(g.tangent);
  d["gap"] = g.gap;
  d["t"] = g.t;
  d["tangentialPosition"] = g.tangentialPosition;
  d["edgeLength"] = g.edgeLength;
  d["length"] = g.length;
  return d;
}

// The cover of `vertices` as plain Python data; `points` (optional (M, 2)): the element holding
// each point (-1 outside the grain), its three weights and their patch ids.
py::dict coverToDict(const py::object& vertices, Real spacing, const py::object& box,
                     const py::object& points) {
  const ConvexPolygon grain(pointsFromArray(vertices, "vertices"), "vertices");
  const MathematicalCover mesh(meshBox(grain, box), spacing);
  const PhysicalCover cover(mesh, grain);

  py::dict d;
  d["spacing"] = mesh.spacing();
  d["rowPitch"] = mesh.rowPitch();
  d["columns"] = mesh.columns();
  d["rows"] = mesh.rows();
  d["nodeCount"] = mesh.nodeCount();
  d["triangleCount"] = mesh.triangleCount();
  d["grainArea"] = grain.area();
  d["area"] = cover.area();
  d["counts"] = countsToDict(cover.counts());

  py::list triangles;
  for (std::size_t t : mesh.trianglesNear(grain.aabb())) {
    const auto v = mesh.triangleVertices(t);
    py::dict tri;
    tri["id"] = t;
    tri["nodes"] = idsToArray(mesh.triangle(t));
    tri["vertices"] = pointsToArray({v[0], v[1], v[2]});
    triangles.append(tri);
  }
  d["meshTriangles"] = triangles;

  py::list elements;
  for (const auto& e : cover.elements()) {
    py::dict el;
    el["triangle"] = e.triangle();
    el["nodes"] = idsToArray(e.nodes());
    el["patches"] = idsToArray(e.patches());
    el["polygon"] = pointsToArray(e.polygon());
    el["area"] = e.area();
    el["centroid"] = vecToArray(e.centroid());
    elements.append(el);
  }
  d["elements"] = elements;

  py::list patches;
  for (const auto& p : cover.patches()) {
    py::dict pd;
    pd["node"] = p.node;
    pd["position"] = vecToArray(p.position);
    pd["elements"] = idsToArray(p.elements);
    patches.append(pd);
  }
  d["patches"] = patches;

  if (!points.is_none()) {
    const auto ps = pointsFromArray(points, "points");
    const auto n = static_cast<py::ssize_t>(ps.size());
    py::array_t<std::int64_t> element(n), patch({n, py::ssize_t(3)});
    py::array_t<double> weights({n, py::ssize_t(3)});
    auto el = element.mutable_unchecked<1>();
    auto pa = patch.mutable_unchecked<2>();
    auto w = weights.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const std::size_t id = cover.elementAt(ps[static_cast<std::size_t>(i)]);
      el(i) = id == PhysicalCover::npos ? -1 : static_cast<std::int64_t>(id);
      for (int k = 0; k < 3; ++k) {
        if (id == PhysicalCover::npos) {
          pa(i, k) = -1;
          w(i, k) = 0;
          continue;
        }
        const ManifoldElement& e = cover.elements()[id];
        pa(i, k) = static_cast<std::int64_t>(e.patches()[k]);
        w(i, k) = e.weights().value(k, ps[static_cast<std::size_t>(i)]);
      }
    }
    py::dict at;
    at["element"] = element;
    at["patches"] = patch;
    at["weights"] = weights;
    d["pointWeights"] = at;
  }
  return d;
}

py::dict timeStepsToDict(const py::object& vertices, Real spacing, Real youngModulus,
                         Real poissonRatio, Real density, const std::string& planeModel,
                         const py::object& box, bool withMatrices) {
  const ConvexPolygon grain(pointsFromArray(vertices, "vertices"), "vertices");
  const PhysicalCover cover(MathematicalCover(meshBox(grain, box), spacing), grain);
  const ElasticMaterial material(youngModulus, poissonRatio, density, planeModelFrom(planeModel));
  py::dict d;
  d["maxFrequencyBound"] = maxFrequencyBound(cover, material);
  d["criticalTimeStep"] = criticalTimeStep(cover, material);
  d["altitudeTimeStep"] = altitudeTimeStep(cover, material);
  d["pWaveSpeed"] = pWaveSpeed(material);
  d["counts"] = countsToDict(cover.counts());
  if (withMatrices) {
    d["stiffness"] = Eigen::MatrixXd(assembleStiffness(cover, material));
    d["lumpedMass"] = assembleLumpedMass(cover, material);
  }
  return d;
}

void bindCover(py::module_& m) {
  m.def("nmmCover", &coverToDict, py::arg("vertices"), py::arg("spacing"),
        py::arg("box") = py::none(), py::arg("points") = py::none(),
        "The NMM cover of the convex polygon `vertices` [m] on a regular triangular mesh of side"
        " `spacing` [m] laid over `box` ([[lo.x, lo.y], [hi.x, hi.y]], default the polygon's"
        " bounding box), as a dict: mesh sizes, 'meshTriangles' near the grain (id, nodes,"
        " vertices), 'elements' (triangle, nodes, patches, polygon, area, centroid), 'patches'"
        " (node, position, elements), 'counts', 'area' (sum of element areas) and 'grainArea'."
        " With `points` ((M, 2)), also 'pointWeights': element id (-1 outside), weights and"
        " patch ids (M, 3) at each point. Raises ValueError on bad input.");
  m.def(
      "vertexEdgeContacts",
      [](const py::object& a, const py::object& b, Real reach, Real parallelTolerance,
         Real cornerTolerance, int bodyA, int bodyB) {
        Ig2_Polygon_Polygon_VertexEdgeGeom ig;
        ig.reach = reach;
        ig.parallelTolerance = parallelTolerance;
        ig.cornerTolerance = cornerTolerance;
        const ConvexPolygon pa(pointsFromArray(a, "polygon_a"), "polygon_a");
        const ConvexPolygon pb(pointsFromArray(b, "polygon_b"), "polygon_b");
        py::list out;
        for (const auto& g : ig(pa, bodyA, pb, bodyB)) out.append(contactToDict(g));
        return out;
      },
      py::arg("a"), py::arg("b"), py::arg("reach") = 0.0,
      py::arg("parallelTolerance") = Ig2_Polygon_Polygon_VertexEdgeGeom{}.parallelTolerance,
      py::arg("cornerTolerance") = Ig2_Polygon_Polygon_VertexEdgeGeom{}.cornerTolerance,
      py::arg("bodyA") = 0, py::arg("bodyB") = 1,
      "Vertex-edge contacts of two convex polygons (Ig2_Polygon_Polygon_VertexEdgeGeom), A's"
      " vertices first: dicts with kind ('AngleEdge', 'AngleAngle', 'EdgeEdge'), vertex/edge"
      " body and index, vertex, point, normal, tangent, gap (< 0: penetration), t,"
      " tangentialPosition, edgeLength, length [m]. Raises ValueError on bad input.");
  m.def("nmmTimeSteps", &timeStepsToDict, py::arg("vertices"), py::arg("spacing"),
        py::arg("youngModulus"), py::arg("poissonRatio"), py::arg("density"),
        py::arg("planeModel") = "strain", py::arg("box") = py::none(),
        py::arg("withMatrices") = false,
        "Time-step estimates of the grain `vertices` meshed at `spacing` (see nmmCover) with an"
        " ElasticMaterial (E [Pa], nu, rho [kg/m^3], planeModel 'strain' or 'stress'):"
        " maxFrequencyBound [rad/s], criticalTimeStep = 2 / bound [s], altitudeTimeStep [s],"
        " pWaveSpeed [m/s], counts; withMatrices adds the dense 'stiffness' K [N/m] and the"
        " 'lumpedMass' [kg/m] per DOF (patch p: DOFs 2p, 2p+1). Raises ValueError on bad input.");
}

}  // namespace capnmm::python
