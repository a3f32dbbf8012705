// SPDX-License-Identifier: MIT
#include "scene/VtkRecorder.hpp"

#include <cstdio>

#include "cover/cover_assembly.hpp"
#include "integrator/corotational_forces.hpp"
#include "scene/scene.hpp"

namespace capnmm {

namespace {

// Appends `ring` as one polygon cell of `mesh`; returns the first new point id.
int addRing(VtkMesh& mesh, const std::vector<Vec2>& ring) {
  const int first = static_cast<int>(mesh.points.size());
  std::vector<int> cell;
  for (const Vec2& p : ring) {
    cell.push_back(static_cast<int>(mesh.points.size()));
    mesh.points.push_back(p);
  }
  mesh.cells.push_back(std::move(cell));
  return first;
}

std::string numbered(const std::string& prefix, const char* kind, long iter) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%08ld", iter);
  return prefix + kind + "." + digits + ".vtu";
}

// The file name relative to the .pvd's directory (both share the prefix's directory).
std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

VtkMesh grainsMesh(const Scene& scene) {
  VtkMesh mesh;
  VtkField<SymTensor2> stress{"stress", {}};
  VtkField<Real> id{"id", {}}, energy{"energyDensity", {}};
  VtkField<Vec2> displacement{"displacement", {}};
  for (const auto& b : scene.bodies()) {
    if (!b->isDeformable()) continue;
    const DeformableGrain& g = b->grain();
    const auto responses = elementResponses(g.cover, g.material, g.state.u);
    const Real nu = g.material.poissonRatio();
    const bool planeStrain = g.material.planeModel() == PlaneModel::PlaneStrain;
    for (std::size_t e = 0; e < responses.size(); ++e) {
      const ManifoldElement& el = g.cover.elements()[e];
      const ElementVector ue = gatherElementDisplacement(el, g.state.u);
      std::vector<Vec2> ring;
      for (const Vec2& X : el.polygon()) {
        const auto w = el.weights().values(X);
        const Vec2 u = w[0] * ue.segment<2>(0) + w[1] * ue.segment<2>(2) + w[2] * ue.segment<2>(4);
        ring.push_back(X + u);
        displacement.values.push_back(u);
      }
      addRing(mesh, ring);
      const Voigt s = stressInGlobalFrame(responses[e]);
      stress.values.push_back({s[0], s[1], s[2], planeStrain ? nu * (s[0] + s[1]) : 0});
      id.values.push_back(b->id);
      energy.values.push_back(responses[e].energy / el.area());
    }
  }
  mesh.cellData.tensors.push_back(std::move(stress));
  mesh.cellData.scalars.push_back(std::move(id));
  mesh.cellData.scalars.push_back(std::move(energy));
  mesh.pointData.vectors.push_back(std::move(displacement));
  return mesh;
}

VtkMesh contactsMesh(const Scene& scene) {
  VtkMesh mesh;
  VtkField<Vec2> force{"force", {}};
  VtkField<Real> fn{"fn", {}}, fs{"fs", {}}, gap{"gap", {}}, state{"state", {}}, kind{"kind", {}},
      vertexBody{"vertexBody", {}}, edgeBody{"edgeBody", {}};
  const InteractionContainer& ic = scene.interactions;
  for (std::size_t k = 0; k < ic.geoms.size() && k < ic.forces.size(); ++k) {
    const ContactForce& f = ic.forces[k];
    if (f.state == ContactState::Open) continue;
    addRing(mesh, {f.point});
    force.values.push_back(f.forceOnVertexBody);
    fn.values.push_back(f.normalForce);
    fs.values.push_back(f.shearForce);
    gap.values.push_back(ic.geoms[k].gap);
    state.values.push_back(f.state == ContactState::Locked ? 1 : 2);
    kind.values.push_back(static_cast<Real>(ic.geoms[k].kind));
    vertexBody.values.push_back(ic.geoms[k].vertexBody);
    edgeBody.values.push_back(ic.geoms[k].edgeBody);
  }
  mesh.cellData.vectors.push_back(std::move(force));
  for (auto* a : {&fn, &fs, &gap, &state, &kind, &vertexBody, &edgeBody})
    mesh.cellData.scalars.push_back(std::move(*a));
  return mesh;
}

VtkMesh wallsMesh(const Scene& scene) {
  VtkMesh mesh;
  VtkField<Real> id{"id", {}};
  VtkField<Vec2> velocity{"velocity", {}}, force{"force", {}};
  for (const auto& b : scene.bodies()) {
    if (b->isDeformable()) continue;
    addRing(mesh, b->current());
    id.values.push_back(b->id);
    velocity.values.push_back(b->rigid().velocity);
    force.values.push_back(b->rigid().force);
  }
  mesh.cellData.scalars.push_back(std::move(id));
  mesh.cellData.vectors.push_back(std::move(velocity));
  mesh.cellData.vectors.push_back(std::move(force));
  return mesh;
}

void VtkRecorder::action(Scene& scene) {
  if (!grains_ || collectionsFor_ != fileName) {
    grains_ = std::make_unique<PvdCollection>(fileName + "grains.pvd");
    contacts_ = std::make_unique<PvdCollection>(fileName + "contacts.pvd");
    walls_ = std::make_unique<PvdCollection>(fileName + "walls.pvd");
    collectionsFor_ = fileName;
  }
  const struct {
    const char* kind;
    VtkMesh (*mesh)(const Scene&);
    PvdCollection& series;
  } outputs[] = {{"grains", grainsMesh, *grains_},
                 {"contacts", contactsMesh, *contacts_},
                 {"walls", wallsMesh, *walls_}};
  for (const auto& o : outputs) {
    const std::string path = numbered(fileName, o.kind, scene.iter);
    writeVtu(path, o.mesh(scene));
    o.series.add(scene.time, baseName(path));
  }
}

}  // namespace capnmm
