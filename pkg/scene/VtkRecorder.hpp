// SPDX-License-Identifier: MIT
// VtkRecorder.hpp: VtkRecorder, a periodic engine writing the scene for ParaView: deformed
// manifold elements with their stress, contacts with their forces, rigid bodies; one .vtu per
// kind and record, and a .pvd time series per kind (vtk_writer.hpp). 2D, SI.
#pragma once

#include <memory>
#include <string>

#include "io/vtk_writer.hpp"
#include "scene/engine.hpp"

namespace capnmm {

/// VtkRecorder: writes <fileName>grains.<iter>.vtu, <fileName>contacts.<iter>.vtu and
/// <fileName>walls.<iter>.vtu (iter zero-padded to 8 digits) and the three .pvd files next to
/// them; `fileName` is a path prefix whose directory must exist.
class VtkRecorder : public PeriodicEngine {
 public:
  void action(Scene& scene) override;
  std::string className() const override { return "VtkRecorder"; }

  std::string fileName = "capnmm-";  ///< path prefix of every file written

 private:
  std::unique_ptr<PvdCollection> grains_, contacts_, walls_;
  std::string collectionsFor_;  // fileName the collections were opened with
};

/// The deformable grains as a mesh: one polygon cell per manifold element at its current place
/// (x = X + u(X), exact for linear weights), cell data "stress" (global frame, zz from plane
/// strain or 0 in plane stress) [Pa], "id", "energyDensity" [J/m^3]; point data "displacement"
/// [m].
VtkMesh grainsMesh(const Scene& scene);
/// One vertex cell per closed contact at its point: "force" on the vertex body [N/m], "fn",
/// "fs" [N/m], "gap" [m], "state" (1 locked, 2 sliding), "kind" (0 angle-edge, 1 angle-angle,
/// 2 edge-edge), "vertexBody", "edgeBody".
VtkMesh contactsMesh(const Scene& scene);
/// One polygon per rigid body: "id", "velocity" [m/s], "force" (this step's contacts) [N/m].
VtkMesh wallsMesh(const Scene& scene);

}  // namespace capnmm
