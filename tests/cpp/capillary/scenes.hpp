// SPDX-License-Identifier: MIT
// scenes.hpp: the body layouts of the capillary acceptance tests (disk pairs, clusters, plates),
// built from reference_geometry.hpp's exact polygons.
#pragma once

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>
#include <vector>

#include "capillary/capillary_solver.hpp"
#include "reference_geometry.hpp"

namespace capnmm::scene {

inline CapillaryBody polygonBody(const std::vector<Vec2>& vertices, Real theta,
                                 const std::string& label, bool wall = false) {
  return CapillaryBody{ConvexPolygon(vertices, label), theta, wall};
}

/// Two regular n-gons (n even, vertex at angle 0) of circumradius R at (0,0) and (2R + gap, 0).
inline std::vector<CapillaryBody> polygonPair(Real R, int n, Real gap, Real theta) {
  return {polygonBody(reference::regularPolygon(Vec2(0, 0), R, n), theta, "grain 0"),
          polygonBody(reference::regularPolygon(Vec2(2 * R + gap, 0), R, n), theta, "grain 1")};
}

/// 2x2 square of touching regular n-gons (n divisible by 4) centred at (+-R, +-R).
inline std::vector<CapillaryBody> squareCluster(Real R, int n, Real theta) {
  std::vector<CapillaryBody> b;
  const Vec2 centres[4] = {Vec2(-R, -R), Vec2(R, -R), Vec2(R, R), Vec2(-R, R)};
  for (int i = 0; i < 4; ++i)
    b.push_back(polygonBody(reference::regularPolygon(centres[i], R, n), theta,
                            "grain " + std::to_string(i)));
  return b;
}

/// The centres of the three-body cluster: an equilateral triangle of side 2R.
inline std::vector<Vec2> triangleCentres(Real R) {
  return {Vec2(0, 0), Vec2(2 * R, 0), Vec2(R, std::sqrt(Real(3)) * R)};
}

/// Three touching regular n-gons (n divisible by 6) at triangleCentres(R).
inline std::vector<CapillaryBody> triangleCluster(Real R, int n, Real theta) {
  std::vector<CapillaryBody> b;
  const auto c = triangleCentres(R);
  for (int i = 0; i < 3; ++i)
    b.push_back(
        polygonBody(reference::regularPolygon(c[i], R, n), theta, "grain " + std::to_string(i)));
  return b;
}

/// The bay of doc/theory.md Figure 4: grains 0-1 and 1-2 nearly touch; 0 and 2 leave a gap
/// that opens the pore between the three.
inline std::vector<CapillaryBody> bay() {
  return {polygonBody(reference::regularPolygon(Vec2(-1.9, 0), 0.9, 10), 0, "grain 0"),
          polygonBody(reference::regularPolygon(Vec2(0, 0), 1.0, 12), 0, "grain 1"),
          polygonBody(reference::regularPolygon(Vec2(0, 2.1), 1.1, 8), 0, "grain 2")};
}

/// Two plates [0, length] x [-thickness, 0] and [0, length] x [h, h + thickness].
inline std::vector<CapillaryBody> parallelPlates(Real h, Real length, Real thickness, Real theta1,
                                                 Real theta2) {
  return {polygonBody({Vec2(0, -thickness), Vec2(length, -thickness), Vec2(length, 0), Vec2(0, 0)},
                      theta1, "lower plate"),
          polygonBody(
              {Vec2(0, h), Vec2(length, h), Vec2(length, h + thickness), Vec2(0, h + thickness)},
              theta2, "upper plate")};
}

inline Ring squareRing(Real x0, Real y0, Real x1, Real y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

inline Real relErr(Real value, Real expected) {
  return std::abs(value - expected) / std::abs(expected);
}

/// True if `text` contains any of `words`, ignoring case.
inline bool mentionsAny(std::string text, std::initializer_list<std::string> words) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
  };
  text = lower(text);
  for (const auto& w : words)
    if (text.find(lower(w)) != std::string::npos) return true;
  return false;
}

}  // namespace capnmm::scene
