// SPDX-License-Identifier: MIT
// Tests of pkg/io/vtk_writer: exact .vtu round trip, validation without touching files, .pvd.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/vtk_writer.hpp"

namespace capnmm {
namespace {

namespace fs = std::filesystem;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "text: " << (haystack)

// A fresh, empty directory per test, removed afterwards.
class VtkTempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("capnmm_test_vtk_writer_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

class VtkWriter : public VtkTempDir {};
class VtkPvd : public VtkTempDir {};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// One parsed <DataArray>: its opening tag and its whitespace-separated values.
struct ParsedArray {
  std::string tag;
  std::vector<double> values;
};

// The DataArray named `name` inside the element `<section>` of `xml`; fails the test if absent.
ParsedArray dataArray(const std::string& xml, const std::string& section, const std::string& name) {
  ParsedArray out;
  const std::size_t begin = xml.find("<" + section + ">");
  const std::size_t end = xml.find("</" + section + ">");
  if (begin == std::string::npos || end == std::string::npos) {
    ADD_FAILURE() << "no <" << section << "> element";
    return out;
  }
  const std::size_t name_at = xml.find("Name=\"" + name + "\"", begin);
  if (name_at == std::string::npos || name_at > end) {
    ADD_FAILURE() << "no DataArray '" << name << "' in <" << section << ">";
    return out;
  }
  const std::size_t tag_begin = xml.rfind("<DataArray", name_at);
  const std::size_t tag_end = xml.find('>', name_at);
  const std::size_t close = xml.find("</DataArray>", tag_end);
  out.tag = xml.substr(tag_begin, tag_end + 1 - tag_begin);
  std::istringstream body(xml.substr(tag_end + 1, close - tag_end - 1));
  std::string token;
  while (body >> token) out.values.push_back(std::strtod(token.c_str(), nullptr));
  return out;
}

// A triangle and a quad sharing an edge, with every kind of point and cell data.
VtkMesh twoCellMesh() {
  VtkMesh m;
  m.points = {Vec2(0, 0), Vec2(1.0 / 3.0, 0), Vec2(1.0 / 3.0, 0.1), Vec2(0, 2e-300),
              Vec2(-7.123456789012345e17, 0.1)};
  m.cells = {{0, 1, 2}, {0, 2, 3, 4}};
  m.pointData.scalars = {{"pressure", {0.1, -1.0 / 7.0, 1e-310, 5.0, std::sqrt(2.0)}}};
  m.pointData.vectors = {
      {"displacement", {Vec2(1, 2), Vec2(0.3, -0.7), Vec2(1e-9, 3e9), Vec2(0, 0), Vec2(-1, 0.5)}}};
  m.cellData.scalars = {{"saturation", {0.25, 2.0 / 3.0}}};
  m.cellData.vectors = {{"velocity", {Vec2(0.1, 0.2), Vec2(-3.5, 1e-20)}}};
  m.cellData.tensors = {{"stress", {{1.5, -2.5, 0.1, 0.0}, {1.0 / 3.0, 4.0, -0.2, 7.25}}}};
  return m;
}

TEST_F(VtkWriter, TriangleAndQuadRoundTripBitForBit) {
  const VtkMesh m = twoCellMesh();
  const fs::path out = dir_ / "mesh.vtu";
  writeVtu(out.string(), m);
  const std::string xml = slurp(out);

  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  EXPECT_CONTAINS(
      xml, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">");
  EXPECT_CONTAINS(xml, "<Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">");

  const ParsedArray points = dataArray(xml, "Points", "Points");
  EXPECT_CONTAINS(points.tag, "type=\"Float64\"");
  EXPECT_CONTAINS(points.tag, "NumberOfComponents=\"3\"");
  ASSERT_EQ(points.values.size(), 3 * m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    EXPECT_EQ(points.values[3 * i], m.points[i].x()) << i;
    EXPECT_EQ(points.values[3 * i + 1], m.points[i].y()) << i;
    EXPECT_EQ(points.values[3 * i + 2], 0.0) << i;
  }

  const ParsedArray conn = dataArray(xml, "Cells", "connectivity");
  const ParsedArray offsets = dataArray(xml, "Cells", "offsets");
  const ParsedArray types = dataArray(xml, "Cells", "types");
  EXPECT_CONTAINS(conn.tag, "type=\"Int64\"");
  EXPECT_CONTAINS(offsets.tag, "type=\"Int64\"");
  EXPECT_CONTAINS(types.tag, "type=\"UInt8\"");
  EXPECT_EQ(conn.values, (std::vector<double>{0, 1, 2, 0, 2, 3, 4}));
  EXPECT_EQ(offsets.values, (std::vector<double>{3, 7}));
  EXPECT_EQ(types.values, (std::vector<double>{7, 7}));

  const ParsedArray pressure = dataArray(xml, "PointData", "pressure");
  EXPECT_CONTAINS(pressure.tag, "NumberOfComponents=\"1\"");
  EXPECT_EQ(pressure.values, m.pointData.scalars[0].values);

  const ParsedArray disp = dataArray(xml, "PointData", "displacement");
  EXPECT_CONTAINS(disp.tag, "NumberOfComponents=\"3\"");
  ASSERT_EQ(disp.values.size(), 3 * m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Vec2& v = m.pointData.vectors[0].values[i];
    EXPECT_EQ(disp.values[3 * i], v.x()) << i;
    EXPECT_EQ(disp.values[3 * i + 1], v.y()) << i;
    EXPECT_EQ(disp.values[3 * i + 2], 0.0) << i;
  }

  const ParsedArray sat = dataArray(xml, "CellData", "saturation");
  EXPECT_EQ(sat.values, m.cellData.scalars[0].values);
  const ParsedArray vel = dataArray(xml, "CellData", "velocity");
  EXPECT_EQ(vel.values, (std::vector<double>{0.1, 0.2, 0, -3.5, 1e-20, 0}));

  const ParsedArray stress = dataArray(xml, "CellData", "stress");
  EXPECT_CONTAINS(stress.tag, "NumberOfComponents=\"9\"");
  EXPECT_EQ(stress.values, (std::vector<double>{1.5, 0.1, 0, 0.1, -2.5, 0, 0, 0, 0,               //
                                                1.0 / 3.0, -0.2, 0, -0.2, 4.0, 0, 0, 0, 7.25}));  //
}

TEST_F(VtkWriter, CellTypeFollowsPointCountVertexLinePolygon) {
  VtkMesh m;
  m.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(2, 2)};
  m.cells = {{4}, {0, 1}, {1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3, 4}};
  const fs::path out = dir_ / "types.vtu";
  writeVtu(out.string(), m);
  const std::string xml = slurp(out);
  EXPECT_EQ(dataArray(xml, "Cells", "types").values, (std::vector<double>{1, 3, 7, 7, 7}));
  EXPECT_EQ(dataArray(xml, "Cells", "offsets").values, (std::vector<double>{1, 3, 6, 10, 15}));
}

TEST_F(VtkWriter, ArrayNamesAreXmlEscaped) {
  VtkMesh m;
  m.points = {Vec2(0, 0)};
  m.cells = {{0}};
  m.pointData.scalars = {{"a<b&\"c\"", {1.0}}};
  const fs::path out = dir_ / "names.vtu";
  writeVtu(out.string(), m);
  EXPECT_CONTAINS(slurp(out), "Name=\"a&lt;b&amp;&quot;c&quot;\"");
}

// The message of the InputError that writeVtu(path, m) throws ("" if none is thrown).
std::string errorOf(const fs::path& path, const VtkMesh& m) {
  try {
    writeVtu(path.string(), m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(VtkWriter, WrongArrayLengthThrowsNamingArrayAndLengthsAndKeepsOldFile) {
  const fs::path out = dir_ / "mesh.vtu";
  writeVtu(out.string(), twoCellMesh());
  const std::string good = slurp(out);

  VtkMesh bad = twoCellMesh();
  bad.pointData.vectors[0].values.pop_back();
  std::string msg = errorOf(out, bad);
  EXPECT_CONTAINS(msg, "pointData 'displacement'");
  EXPECT_CONTAINS(msg, "has 4 values but the mesh has 5 points");

  bad = twoCellMesh();
  bad.cellData.tensors[0].values.push_back({});
  msg = errorOf(out, bad);
  EXPECT_CONTAINS(msg, "cellData 'stress'");
  EXPECT_CONTAINS(msg, "has 3 values but the mesh has 2 cells");

  EXPECT_EQ(slurp(out), good);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);  // no temporary left behind
}

TEST_F(VtkWriter, NonFiniteValueThrowsNamingArrayAndIndexAndKeepsOldFile) {
  const fs::path out = dir_ / "mesh.vtu";
  writeVtu(out.string(), twoCellMesh());
  const std::string good = slurp(out);

  VtkMesh bad = twoCellMesh();
  bad.pointData.scalars[0].values[3] = std::numeric_limits<Real>::quiet_NaN();
  std::string msg = errorOf(out, bad);
  EXPECT_CONTAINS(msg, "pointData 'pressure'[3]: not finite (nan)");

  bad = twoCellMesh();
  bad.cellData.tensors[0].values[1].xy = -std::numeric_limits<Real>::infinity();
  msg = errorOf(out, bad);
  EXPECT_CONTAINS(msg, "cellData 'stress'[1].xy: not finite (-inf)");

  bad = twoCellMesh();
  bad.points[2].y() = std::numeric_limits<Real>::quiet_NaN();
  msg = errorOf(out, bad);
  EXPECT_CONTAINS(msg, "points[2].y: not finite");

  EXPECT_EQ(slurp(out), good);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

TEST_F(VtkWriter, InvalidMeshCreatesNoFile) {
  const fs::path out = dir_ / "never.vtu";
  VtkMesh bad = twoCellMesh();
  bad.cells[1][2] = 5;
  EXPECT_CONTAINS(errorOf(out, bad), "cells[1][2]: point id out of range [0, 5) (5)");
  bad = twoCellMesh();
  bad.cells[0].clear();
  EXPECT_CONTAINS(errorOf(out, bad), "cells[0]: has no point ids");
  bad = twoCellMesh();
  bad.cellData.vectors[0].name = "saturation";
  EXPECT_CONTAINS(errorOf(out, bad), "cellData 'saturation': duplicate array name");
  bad = twoCellMesh();
  bad.pointData.scalars[0].name = "p\n";
  EXPECT_CONTAINS(errorOf(out, bad), "pointData 'p\n': contains a control character");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir_));
}

// The (timestep, file) attributes of every <DataSet> in a .pvd text, in file order.
std::vector<std::pair<double, std::string>> pvdEntries(const std::string& xml) {
  std::vector<std::pair<double, std::string>> out;
  for (std::size_t at = xml.find("<DataSet "); at != std::string::npos;
       at = xml.find("<DataSet ", at + 1)) {
    const std::size_t t = xml.find("timestep=\"", at) + 10;
    const std::size_t f = xml.find("file=\"", at) + 6;
    out.emplace_back(std::strtod(xml.c_str() + t, nullptr), xml.substr(f, xml.find('"', f) - f));
  }
  return out;
}

TEST_F(VtkPvd, ListsEntriesInOrderWithTimesAfterEveryAdd) {
  const fs::path pvd = dir_ / "series.pvd";
  PvdCollection series(pvd.string());
  EXPECT_FALSE(fs::exists(pvd));

  series.add(0.0, "step_0000.vtu");
  std::string xml = slurp(pvd);
  EXPECT_CONTAINS(xml, "<VTKFile type=\"Collection\"");
  EXPECT_CONTAINS(xml, "<Collection>");
  EXPECT_EQ(pvdEntries(xml), (std::vector<std::pair<double, std::string>>{{0.0, "step_0000.vtu"}}));

  series.add(1e-3 / 3.0, "step_0001.vtu");
  series.add(2.5e-3, "sub/step_0002.vtu");
  const std::vector<std::pair<double, std::string>> expected = {
      {0.0, "step_0000.vtu"}, {1e-3 / 3.0, "step_0001.vtu"}, {2.5e-3, "sub/step_0002.vtu"}};
  EXPECT_EQ(pvdEntries(slurp(pvd)), expected);
  EXPECT_EQ(series.entries(), expected);
}

TEST_F(VtkPvd, NonFiniteTimeThrowsAndKeepsFile) {
  const fs::path pvd = dir_ / "series.pvd";
  PvdCollection series(pvd.string());
  series.add(0.5, "a.vtu");
  const std::string good = slurp(pvd);
  try {
    series.add(std::numeric_limits<Real>::quiet_NaN(), "b.vtu");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "pvd time of 'b.vtu': not finite");
  }
  EXPECT_THROW(series.add(1.0, ""), InputError);
  EXPECT_EQ(slurp(pvd), good);
  EXPECT_EQ(series.entries().size(), 1u);
}

}  // namespace
}  // namespace capnmm
