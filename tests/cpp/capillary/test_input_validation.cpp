// SPDX-License-Identifier: MIT
// test_input_validation.cpp: every bad input throws capnmm::InputError whose message names the
// problem (and, for polygons, the body's label).
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.hpp"
#include "scenes.hpp"

namespace capnmm {
namespace {

using scene::mentionsAny;

constexpr Real kR = 1e-5;

/// Runs f, expects an InputError whose message mentions one of `words`; returns the message.
template <class F>
std::string expectInputError(F&& f, std::initializer_list<std::string> words) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_TRUE(mentionsAny(e.what(), words)) << "message: " << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

std::vector<Vec2> unitSquare(Real x0 = 0, Real y0 = 0, Real s = kR) {
  return {Vec2(x0, y0), Vec2(x0 + s, y0), Vec2(x0 + s, y0 + s), Vec2(x0, y0 + s)};
}

std::vector<CapillaryBody> twoSquares(Real theta0 = 0, Real theta1 = 0) {
  return {scene::polygonBody(unitSquare(0, 0), theta0, "grain 0"),
          scene::polygonBody(unitSquare(kR, 0), theta1, "grain 1")};
}

TEST(InputValidation, PolygonWithFewerThanThreeVerticesIsRejected) {
  const auto msg = expectInputError(
      [] {
        ConvexPolygon({Vec2(0, 0), Vec2(kR, 0)}, "grain 7");
      },
      {"3 vertices", "three"});
  EXPECT_TRUE(mentionsAny(msg, {"grain 7"})) << msg;
  expectInputError([] { ConvexPolygon({}, "grain 7"); }, {"3 vertices", "three"});
}

TEST(InputValidation, NonFiniteCoordinateIsRejected) {
  for (Real bad : {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity()}) {
    const auto msg = expectInputError(
        [bad] {
          ConvexPolygon({Vec2(0, 0), Vec2(kR, 0), Vec2(bad, kR)}, "grain 3");
        },
        {"finite", "nan", "inf"});
    EXPECT_TRUE(mentionsAny(msg, {"grain 3"})) << msg;
  }
}

TEST(InputValidation, NonConvexPolygonIsRejected) {
  // a simple (non-crossing) arrow-head with a reflex vertex at (1, 0.5)
  const auto msg = expectInputError(
      [] {
        ConvexPolygon({Vec2(0, 0), Vec2(2 * kR, 0), Vec2(2 * kR, 2 * kR), Vec2(kR, 0.5 * kR),
                       Vec2(0, 2 * kR)},
                      "grain 4");
      },
      {"convex"});
  EXPECT_TRUE(mentionsAny(msg, {"grain 4"})) << msg;
}

TEST(InputValidation, SelfIntersectingPolygonIsRejected) {
  // bow tie
  expectInputError(
      [] {
        ConvexPolygon({Vec2(0, 0), Vec2(kR, kR), Vec2(kR, 0), Vec2(0, kR)}, "grain 5");
      },
      {"simple", "cross", "intersect"});
}

TEST(InputValidation, StarPolygonTurningLeftEverywhereIsNotSimple) {
  // A pentagram turns left at every vertex but winds twice: the linear winding test refuses it
  // (and a polygon of 100 000 vertices is checked in linear time, not by all edge pairs).
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) star.push_back(kR * unitAt(kPi / 2 + 4 * kPi * k / 5));
  expectInputError([&] { ConvexPolygon(star, "grain 7"); }, {"simple"});
  std::vector<Vec2> fine;
  for (int k = 0; k < 100000; ++k) fine.push_back(kR * unitAt(2 * kPi * k / 100000));
  EXPECT_NEAR(ConvexPolygon(fine, "fine").area(), kPi * kR * kR, 1e-8 * kR * kR);
}

TEST(InputValidation, CoordinatesWhoseSquaresOverflowAreRefusedAsTooFarOut) {
  // 1e200 m used to end in "fewer than 3 distinct vertices" (the length scale overflowed)
  expectInputError(
      [] { ConvexPolygon({Vec2(0, 0), Vec2(1e200, 0), Vec2(1e200, 1e200)}, "grain 2"); },
      {"too far out"});
}

TEST(InputValidation, ZeroAreaPolygonIsRejected) {
  // collinear vertices; after dropping collinear points fewer than three distinct ones remain
  expectInputError(
      [] {
        ConvexPolygon({Vec2(0, 0), Vec2(kR, 0), Vec2(2 * kR, 0)}, "grain 6");
      },
      {"area", "distinct", "degenerate", "collinear"});
  expectInputError(
      [] {
        ConvexPolygon({Vec2(kR, kR), Vec2(kR, kR), Vec2(kR, kR)}, "grain 6");
      },
      {"area", "distinct", "degenerate", "coincide"});
}

TEST(InputValidation, ContactAngleOutsideZeroToPiIsRejected) {
  for (Real bad : {-0.1, kPi + 0.1, std::numeric_limits<Real>::quiet_NaN()}) {
    expectInputError([bad] { CapillarySolver(twoSquares(0, bad), CapillaryOptions{}); },
                     {"contact angle", "contact_angle", "contactangle", "theta"});
  }
  // the ends of the range are fine
  EXPECT_NO_THROW(CapillarySolver(twoSquares(0, kPi), CapillaryOptions{}));
}

TEST(InputValidation, OverlappingBodiesBeyondToleranceAreRejected) {
  std::vector<CapillaryBody> b = {scene::polygonBody(unitSquare(0, 0), 0, "grain 0"),
                                  scene::polygonBody(unitSquare(0.5 * kR, 0), 0, "grain 1")};
  expectInputError([&] { CapillarySolver(b, CapillaryOptions{}); }, {"overlap"});
  // 1 % of the smaller body's area is within the default 5 % allowance
  std::vector<CapillaryBody> ok = {scene::polygonBody(unitSquare(0, 0), 0, "grain 0"),
                                   scene::polygonBody(unitSquare(0.99 * kR, 0), 0, "grain 1")};
  EXPECT_NO_THROW(CapillarySolver(ok, CapillaryOptions{}));
}

TEST(InputValidation, NonPositiveRadiusIsRejected) {
  const CapillarySolver solver(twoSquares(), CapillaryOptions{});
  for (Real bad : {0.0, -1e-6, std::numeric_limits<Real>::quiet_NaN()}) {
    expectInputError([&] { solver.solveRadius(bad); }, {"radius"});
    expectInputError([&] { solver.waterAreaAt(bad); }, {"radius"});
  }
  for (Real bad : {0.0, -1e3})
    expectInputError([&] { solver.solveSuction(bad); }, {"suction", "radius"});
}

TEST(InputValidation, NegativeOrTooLargeWaterTargetIsRejected) {
  const CapillarySolver solver(twoSquares(), CapillaryOptions{});
  expectInputError([&] { solver.solveWaterArea(-1e-12); }, {"area", "target", "water"});
  // far more water than the pair can hold in menisci (the convex hull is 2 R^2)
  expectInputError([&] { solver.solveWaterArea(100 * kR * kR); }, {"area", "target", "water"});
  expectInputError([&] { solver.solveWaterArea(std::numeric_limits<Real>::quiet_NaN()); },
                   {"area", "target", "water"});
}

TEST(InputValidation, NonPositiveSurfaceTensionIsRejected) {
  for (Real bad : {0.0, -0.07}) {
    CapillaryOptions o;
    o.surfaceTension = bad;
    expectInputError([&] { CapillarySolver(twoSquares(), o); }, {"tension", "surface"});
  }
}

}  // namespace
}  // namespace capnmm
