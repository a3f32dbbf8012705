// SPDX-License-Identifier: MIT
// The ParaView output of a scene: a grain under a linear displacement field appears as its
// manifold elements at x = X + u(X) with the exact uniform stress D eps in every cell; the
// recorder writes one file per kind and record and lists them in the .pvd series.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/VtkRecorder.hpp"
#include "scene_fixtures.hpp"

namespace capnmm {
namespace {

using testing::box;

TEST(VtkRecorder, LinearFieldGivesDeformedElementsWithExactStress) {
  Scene scene;
  const int id = scene.addBody(testing::grain(box({0, 0}, {1e-3, 1e-3}), 1e8, 0.3, 2650, 3e-4, 0));
  Body& b = scene.body(id);
  // u = G X with a small symmetric gradient (no rotation, so corotational = linear).
  const Real exx = 1e-4, eyy = -2e-4, exy = 5e-5;
  Mat2 G;
  G << exx, exy, exy, eyy;
  b.grain().state.u = b.grain().cover.patchValuesOf([&](const Vec2& X) -> Vec2 { return G * X; });
  b.updateBoundary();
  const VtkMesh mesh = grainsMesh(scene);
  ASSERT_EQ(mesh.cells.size(), b.grain().cover.elements().size());
  const Voigt sigma = b.grain().material.elasticity() * Voigt(exx, eyy, 2 * exy);
  const auto& stress = mesh.cellData.tensors[0].values;
  for (const SymTensor2& s : stress) {
    EXPECT_NEAR(s.xx, sigma[0], 1e-9 * sigma.norm());
    EXPECT_NEAR(s.yy, sigma[1], 1e-9 * sigma.norm());
    EXPECT_NEAR(s.xy, sigma[2], 1e-9 * sigma.norm());
    EXPECT_NEAR(s.zz, 0.3 * (sigma[0] + sigma[1]), 1e-9 * sigma.norm());  // plane strain
  }
  std::size_t point = 0;
  for (const ManifoldElement& e : b.grain().cover.elements())
    for (const Vec2& X : e.polygon()) {
      EXPECT_LT((mesh.points[point] - (X + G * X)).norm(), 1e-15);
      EXPECT_LT((mesh.pointData.vectors[0].values[point] - G * X).norm(), 1e-15);
      ++point;
    }
}

TEST(VtkRecorder, WritesEveryPeriodAndListsTheSeries) {
  const auto dir = std::filesystem::temp_directory_path() / "capnmm_vtk_recorder_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Scene scene;
  scene.gravity = Vec2(0, -9.81);
  scene.addBody(testing::wall(box({-1e-3, -1e-3}, {2e-3, 0}), 1e8, 0));
  scene.addBody(testing::grain(box({0, 0}, {1e-3, 1e-3}), 1e8, 0.3, 2650, 3e-4, 0));
  testing::standardEngines(scene, 1e-5);
  auto recorder = std::make_shared<VtkRecorder>();
  recorder->fileName = (dir / "run-").string();
  recorder->iterPeriod = 10;
  scene.engines.push_back(recorder);
  scene.run(25);  // records at iter 0, 10, 20
  for (const char* kind : {"grains", "contacts", "walls"}) {
    for (long it : {0L, 10L, 20L}) {
      char name[64];
      std::snprintf(name, sizeof name, "run-%s.%08ld.vtu", kind, it);
      EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
    }
    std::ifstream pvd(dir / (std::string("run-") + kind + ".pvd"));
    std::stringstream text;
    text << pvd.rdbuf();
    std::size_t count = 0;
    for (auto at = text.str().find("<DataSet"); at != std::string::npos;
         at = text.str().find("<DataSet", at + 1))
      ++count;
    EXPECT_EQ(count, 3u) << kind;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace capnmm
