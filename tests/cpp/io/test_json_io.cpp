// SPDX-License-Identifier: MIT
// Tests of pkg/io/json_io: input validation messages, result round trip, atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "io/json_io.hpp"

namespace capnmm {
namespace {

namespace fs = std::filesystem;

const char* kSquare = "[[0, 0], [1e-3, 0], [1e-3, 1e-3], [0, 1e-3]]";

std::string input(const std::string& bodies, const std::string& extra = "") {
  return std::string("{\"surface_tension\": 0.07275, ") + extra + "\"bodies\": " + bodies + "}";
}

// The message of the InputError that parsing `text` throws ("" if none is thrown).
std::string errorOf(const std::string& text) {
  try {
    parseCapillaryInput(text, "in.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

TEST(JsonInput, ReadsBodiesAndOptions) {
  const std::string text =
      "{\"surface_tension\": 0.05, \"pore_area\": 2e-6,"
      " \"domain\": [[-1, -1], [1, -1], [1, 1], [-1, 1]],"
      " \"bodies\": [{\"vertices\": " +
      std::string(kSquare) +
      ", \"contact_angle_deg\": 30},"
      " {\"vertices\": [[2e-3, 0], [3e-3, 0], [2.5e-3, 1e-3]], \"wall\": true}]}";
  const CapillaryInput in = parseCapillaryInput(text);
  EXPECT_DOUBLE_EQ(in.options.surfaceTension, 0.05);
  ASSERT_TRUE(in.options.poreArea.has_value());
  EXPECT_DOUBLE_EQ(*in.options.poreArea, 2e-6);
  ASSERT_TRUE(in.options.domain.has_value());
  EXPECT_EQ(in.options.domain->size(), 4u);
  ASSERT_EQ(in.bodies.size(), 2u);
  EXPECT_NEAR(in.bodies[0].contactAngle, kPi / 6, 1e-15);
  EXPECT_FALSE(in.bodies[0].wall);
  EXPECT_NEAR(in.bodies[0].shape.area(), 1e-6, 1e-18);
  EXPECT_DOUBLE_EQ(in.bodies[1].contactAngle, 0.0);
  EXPECT_TRUE(in.bodies[1].wall);
  EXPECT_EQ(in.bodies[1].shape.size(), 3u);
}

TEST(JsonInput, OptionalFieldsMayBeNullOrAbsent) {
  const CapillaryInput in = parseCapillaryInput(
      input("[{\"vertices\": " + std::string(kSquare) + "}]", "\"pore_area\": null, "));
  EXPECT_FALSE(in.options.poreArea.has_value());
  EXPECT_FALSE(in.options.domain.has_value());
}

TEST(JsonInput, DeepNestingIsRefusedNotACrash) {
  // 100 000 nested brackets used to overflow the stack (the error message dumped the value).
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_CONTAINS(errorOf(input(deep)), "nested deeper than 64 levels");
  EXPECT_CONTAINS(errorOf(input(deep)), "in.json");
  // Nesting up to the limit is read (and refused for its content, not its depth).
  const std::string ok = std::string(60, '[') + std::string(60, ']');
  EXPECT_CONTAINS(errorOf(input(ok)), "bodies");
  EXPECT_EQ(errorOf(input(ok)).find("nested"), std::string::npos);
}

TEST(JsonInput, NullContactAngleOrWallIsAnErrorNotTheDefault) {
  // "contact_angle_deg": null used to be read as 0 (perfect wetting)
  EXPECT_CONTAINS(
      errorOf(input("[{\"vertices\": " + std::string(kSquare) + ", \"contact_angle_deg\": null}]")),
      "bodies[0].contact_angle_deg: must be a number (got null)");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": " + std::string(kSquare) + ", \"wall\": null}]")),
                  "bodies[0].wall");
}

TEST(JsonInput, ContactAngleOutOfRangeNamesFieldAndValue) {
  const std::string body = "{\"vertices\": " + std::string(kSquare) + "}";
  const std::string bad =
      "{\"vertices\": " + std::string(kSquare) + ", \"contact_angle_deg\": 200}";
  const std::string msg = errorOf(input("[" + body + "," + body + "," + body + "," + bad + "]"));
  EXPECT_EQ(msg, "bodies[3].contact_angle_deg: must be in [0, 180] (got 200)");
  EXPECT_CONTAINS(
      errorOf(input("[{\"vertices\": " + std::string(kSquare) + ", \"contact_angle_deg\": -1}]")),
      "bodies[0].contact_angle_deg");
}

TEST(JsonInput, UnknownKeysAreErrors) {
  EXPECT_CONTAINS(errorOf(input("[]", "\"colour\": 1, ")), "colour: unknown key");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": " + std::string(kSquare) + ", \"mass\": 1}]")),
                  "bodies[0].mass: unknown key");
}

TEST(JsonInput, MissingOrEmptyBodies) {
  EXPECT_CONTAINS(errorOf("{\"surface_tension\": 0.07}"), "bodies: missing");
  EXPECT_CONTAINS(errorOf(input("[]")), "bodies: must contain at least one body");
  EXPECT_CONTAINS(errorOf(input("{}")), "bodies: must be an array");
  EXPECT_CONTAINS(errorOf(input("[3]")), "bodies[0]: must be a JSON object (got 3)");
  EXPECT_CONTAINS(errorOf(input("[{}]")), "bodies[0].vertices: missing");
}

TEST(JsonInput, SurfaceTensionMustBeFinitePositive) {
  const std::string bodies = "[{\"vertices\": " + std::string(kSquare) + "}]";
  EXPECT_CONTAINS(errorOf("{\"bodies\": " + bodies + "}"), "surface_tension: missing");
  EXPECT_EQ(errorOf("{\"surface_tension\": 0, \"bodies\": " + bodies + "}"),
            "surface_tension: must be > 0 (got 0)");
  EXPECT_EQ(errorOf("{\"surface_tension\": -0.5, \"bodies\": " + bodies + "}"),
            "surface_tension: must be > 0 (got -0.5)");
  EXPECT_EQ(errorOf("{\"surface_tension\": \"water\", \"bodies\": " + bodies + "}"),
            "surface_tension: must be a number (got \"water\")");
  EXPECT_CONTAINS(errorOf("{\"surface_tension\": true, \"bodies\": " + bodies + "}"),
                  "surface_tension: must be a number (got true)");
  EXPECT_EQ(errorOf("{\"surface_tension\": NaN, \"bodies\": " + bodies + "}"),
            "surface_tension: must be a finite number (got NaN)");
  EXPECT_EQ(errorOf("{\"surface_tension\": Infinity, \"bodies\": " + bodies + "}"),
            "surface_tension: must be a finite number (got Infinity)");
}

TEST(JsonInput, PoreAreaAndDomainValidated) {
  const std::string bodies = "[{\"vertices\": " + std::string(kSquare) + "}]";
  EXPECT_EQ(errorOf(input(bodies, "\"pore_area\": -1, ")), "pore_area: must be > 0 (got -1)");
  EXPECT_CONTAINS(errorOf(input(bodies, "\"domain\": [[0, 0], [1, 0]], ")),
                  "domain: must have at least 3 points (got 2)");
  EXPECT_CONTAINS(errorOf(input(bodies, "\"domain\": [[0, 0], [1, 0], [2, 0]], ")),
                  "domain: must enclose a non-zero area");
  EXPECT_CONTAINS(errorOf(input(bodies, "\"domain\": [[0, 0], [1, 0], [1]], ")),
                  "domain[2]: must be a point [x, y] (got [1])");
}

TEST(JsonInput, BadVerticesNameTheField) {
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": [[0, 0], [1, 0], [1, \"a\"]]}]")),
                  "bodies[0].vertices[2][1]: must be a number (got \"a\")");
  EXPECT_EQ(errorOf(input("[{\"vertices\": [[0, 0], [1, NaN], [1, 1]]}]")),
            "bodies[0].vertices[1][1]: must be a finite number (got NaN)");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": [[0, 0], [1, -Infinity], [1, 1]]}]")),
                  "bodies[0].vertices[1][1]: must be a finite number (got -Infinity)");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": [[0, 0], [1, 1e999], [1, 1]]}]")),
                  "in.json: invalid JSON: number overflow parsing '1e999'");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": 5}]")), "bodies[0].vertices: must be an array");
  // Geometry errors come from ConvexPolygon, labelled with the body's path.
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": " + std::string(kSquare) +
                                "}, {\"vertices\": [[0, 0], [1, 0]]}]")),
                  "bodies[1]: a polygon needs at least 3 vertices (got 2)");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": [[0, 0], [2, 1], [0, 2], [1, 1]]}]")),
                  "bodies[0]: polygon is not convex");
  EXPECT_CONTAINS(errorOf(input("[{\"vertices\": " + std::string(kSquare) + ", \"wall\": 1}]")),
                  "bodies[0].wall: must be true or false (got 1)");
}

TEST(JsonInput, NonFiniteTokensInsideStringsAndCommentsAreLeftAlone) {
  // "NaN" inside a string is just a string; comments are allowed.
  EXPECT_CONTAINS(errorOf("{\"surface_tension\": \"NaN\", \"bodies\": []}"),
                  "surface_tension: must be a number (got \"NaN\")");
  const CapillaryInput in = parseCapillaryInput(
      "// NaN \"quoted\n{\"surface_tension\": 0.07, /* Infinity */ \"bodies\": [{\"vertices\": " +
      std::string(kSquare) + "}]}");
  EXPECT_DOUBLE_EQ(in.options.surfaceTension, 0.07);
}

TEST(JsonInput, SyntaxErrorsAndMissingFilesAreInputErrors) {
  EXPECT_CONTAINS(errorOf("{\"surface_tension\": 0.07,"), "in.json: invalid JSON");
  EXPECT_CONTAINS(errorOf("[1, 2]"), "input: must be a JSON object");
  try {
    readCapillaryInput("/nonexistent/dir/in.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/dir/in.json: cannot open input file");
  }
}

// ---------------------------------------------------------------------------------------------

CapillaryResult sampleResult() {
  CapillaryResult r;
  r.radius = 1.25e-4;
  r.suction = 0.07275 / 1.25e-4;
  r.waterArea = 3.3e-9;
  r.poreArea = 1e-6;
  r.saturation = 3.3e-3;
  r.nMenisci = 1;
  r.chi = 0.1234567890123;
  r.iterations = 7;
  r.areaMatched = false;
  BodyCapillaryResult b;
  b.wettedLength = 2e-4;
  b.perimeter = 4e-3;
  b.forceSuction = Vec2(0.1, -0.2);
  b.forceTension = Vec2(-0.05, 0.3);
  b.force = b.forceSuction + b.forceTension;
  b.torque = -1.0 / 3.0 * 1e-6;
  b.nContactLines = 1;
  r.bodies = {b, b};
  r.bodies[1].torque = 0;
  r.balance.netForce = Vec2(1.0 / 3.0 * 1e-14, -2e-15);
  r.balance.netTorque = 1.0 / 7.0 * 1e-19;
  r.balance.relativeForce = 1.0 / 3.0 * 1e-13;
  r.balance.relativeTorque = 2.5e-12;
  r.balance.closedChains = 2;
  r.balance.closureForce = 1.0 / 9.0;
  MeniscusResult m;
  m.centre = Vec2(1e-3, 1.2e-3);
  m.point1 = Vec2(0.9e-3, 1e-3);
  m.point2 = Vec2(1.1e-3, 1e-3);
  m.body1 = 0;
  m.body2 = 1;
  m.sweep = 1.5;
  r.menisci = {m};
  WaterPolygon w;
  w.outer = {Vec2(0, 0), Vec2(1e-3, 0), Vec2(0, 1e-3)};
  w.holes = {{Vec2(1e-4, 1e-4), Vec2(1e-4, 2e-4), Vec2(2e-4, 1e-4)}};
  r.water = {w};
  return r;
}

TEST(JsonResult, HasTheDocumentedKeys) {
  const nlohmann::json j = capillaryResultToJson(sampleResult());
  for (const char* key : {"radius", "suction", "water_area", "pore_area", "saturation", "n_menisci",
                          "chi", "iterations", "area_matched", "bodies", "menisci", "water",
                          "balance"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.size(), 13u);
  for (const char* key : {"net_force", "net_torque", "relative_force", "relative_torque",
                          "closed_chains", "closure_force"})
    EXPECT_TRUE(j["balance"].contains(key)) << key;
  for (const char* key : {"wetted_length", "perimeter", "force", "force_suction", "force_tension",
                          "torque", "n_contact_lines"})
    EXPECT_TRUE(j["bodies"][0].contains(key)) << key;
  for (const char* key : {"centre", "point1", "point2", "body1", "body2", "sweep"})
    EXPECT_TRUE(j["menisci"][0].contains(key)) << key;
  EXPECT_EQ(j["water"][0]["holes"][0].size(), 3u);
  EXPECT_EQ(j["area_matched"], false);
  CapillaryResult unknown = sampleResult();
  unknown.poreArea.reset();
  unknown.saturation.reset();
  const nlohmann::json k = capillaryResultToJson(unknown);
  EXPECT_TRUE(k["pore_area"].is_null());
  EXPECT_TRUE(k["saturation"].is_null());
}

TEST(JsonResult, RoundTripIsExact) {
  const CapillaryResult a = sampleResult();
  const std::string text = capillaryResultToJson(a).dump(2);
  const CapillaryResult b = capillaryResultFromJson(nlohmann::json::parse(text));
  EXPECT_EQ(b.radius, a.radius);
  EXPECT_EQ(b.suction, a.suction);
  EXPECT_EQ(b.waterArea, a.waterArea);
  EXPECT_EQ(b.poreArea, a.poreArea);
  EXPECT_EQ(b.saturation, a.saturation);
  EXPECT_EQ(b.nMenisci, a.nMenisci);
  EXPECT_EQ(b.chi, a.chi);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_EQ(b.areaMatched, a.areaMatched);
  EXPECT_EQ(b.balance.netForce, a.balance.netForce);
  EXPECT_EQ(b.balance.netTorque, a.balance.netTorque);
  EXPECT_EQ(b.balance.relativeForce, a.balance.relativeForce);
  EXPECT_EQ(b.balance.relativeTorque, a.balance.relativeTorque);
  EXPECT_EQ(b.balance.closedChains, a.balance.closedChains);
  EXPECT_EQ(b.balance.closureForce, a.balance.closureForce);
  ASSERT_EQ(b.bodies.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(b.bodies[i].wettedLength, a.bodies[i].wettedLength);
    EXPECT_EQ(b.bodies[i].perimeter, a.bodies[i].perimeter);
    EXPECT_EQ(b.bodies[i].force, a.bodies[i].force);
    EXPECT_EQ(b.bodies[i].forceSuction, a.bodies[i].forceSuction);
    EXPECT_EQ(b.bodies[i].forceTension, a.bodies[i].forceTension);
    EXPECT_EQ(b.bodies[i].torque, a.bodies[i].torque);
    EXPECT_EQ(b.bodies[i].nContactLines, a.bodies[i].nContactLines);
  }
  ASSERT_EQ(b.menisci.size(), 1u);
  EXPECT_EQ(b.menisci[0].centre, a.menisci[0].centre);
  EXPECT_EQ(b.menisci[0].point1, a.menisci[0].point1);
  EXPECT_EQ(b.menisci[0].point2, a.menisci[0].point2);
  EXPECT_EQ(b.menisci[0].body1, 0);
  EXPECT_EQ(b.menisci[0].body2, 1);
  EXPECT_EQ(b.menisci[0].sweep, a.menisci[0].sweep);
  ASSERT_EQ(b.water.size(), 1u);
  EXPECT_EQ(b.water[0].outer, a.water[0].outer);
  ASSERT_EQ(b.water[0].holes.size(), 1u);
  EXPECT_EQ(b.water[0].holes[0], a.water[0].holes[0]);
  // And once more through text: the second serialisation is identical.
  EXPECT_EQ(capillaryResultToJson(b).dump(2), text);
}

TEST(JsonResult, NonFiniteValuesAreRefusedNamingTheField) {
  CapillaryResult r = sampleResult();
  r.bodies[1].forceTension.y() = std::numeric_limits<Real>::quiet_NaN();
  try {
    capillaryResultToJson(r);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), "bodies[1].force_tension[1]");
  }
  r = sampleResult();
  r.saturation = std::numeric_limits<Real>::infinity();
  EXPECT_THROW(capillaryResultToJson(r), std::runtime_error);
}

// ---------------------------------------------------------------------------------------------

class AtomicWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("capnmm_test_json_io_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  fs::path dir_;
};

TEST_F(AtomicWrite, WritesAndReplaces) {
  const fs::path out = dir_ / "out.json";
  writeCapillaryResult(out.string(), sampleResult());
  const CapillaryResult back = capillaryResultFromJson(nlohmann::json::parse(slurp(out)));
  EXPECT_EQ(back.radius, sampleResult().radius);
  CapillaryResult other = sampleResult();
  other.radius = 2e-4;
  writeCapillaryResult(out.string(), other);
  EXPECT_EQ(capillaryResultFromJson(nlohmann::json::parse(slurp(out))).radius, 2e-4);
  EXPECT_EQ(entries(), 1u);  // no temporary files left behind
}

TEST_F(AtomicWrite, FailedWriteLeavesOldFileIntact) {
  const fs::path out = dir_ / "out.json";
  {
    std::ofstream f(out);
    f << "old contents\n";
  }
  CapillaryResult bad = sampleResult();
  bad.radius = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_THROW(writeCapillaryResult(out.string(), bad), std::runtime_error);
  EXPECT_EQ(slurp(out), "old contents\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicWrite, FailedRenameLeavesNoTemporaryFile) {
  // The target is a non-empty directory: rename() must fail, the temp file must be removed.
  const fs::path out = dir_ / "busy";
  fs::create_directories(out / "inner");
  EXPECT_THROW(writeFileAtomic(out.string(), "text"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(out / "inner"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicWrite, MissingDirectoryIsAnError) {
  EXPECT_THROW(writeFileAtomic((dir_ / "no" / "such" / "out.json").string(), "text"),
               std::runtime_error);
  EXPECT_EQ(entries(), 0u);
}

}  // namespace
}  // namespace capnmm
