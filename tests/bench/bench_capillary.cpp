// SPDX-License-Identifier: MIT
// bench_capillary.cpp: timing of the capillary solver on random polygon packings.
//
// Run:  build/bin/capnmm_bench_capillary [--grains N] [--repeat K] [--saturation S]
// Prints, for a packing of N grains in a box, the median / min / max over K repetitions of
//   setup  - building a solver (validation, pore cells) for a configuration,
//   cold   - a volume-controlled solve to Sr = S with no radius guess,
//   warm   - after every grain moved by ~1e-4 of its size: setup + a solve warm-started from
//            the previous radius (what a coupled time step costs),
// and one water-area evaluation at the solved radius (the root finder's unit of work).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "capillary/capillary_solver.hpp"
#include "random_packing.hpp"
#include "timing_stats.hpp"

namespace {

using namespace capnmm;
using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void report(const char* name, const std::vector<double>& t, const std::string& extra) {
  const bench::TimingStats s = bench::timingStats(t);
  std::printf("  %-7s median %9.2f ms   min %9.2f   max %9.2f   %s\n", name, s.median, s.min, s.max,
              extra.c_str());
}

// Every grain translated and rotated by about 1e-4 of its size (walls stay).
std::vector<CapillaryBody> jiggled(const std::vector<CapillaryBody>& bodies, std::mt19937& rng) {
  std::normal_distribution<Real> noise(0, 1);
  std::vector<CapillaryBody> out;
  for (const auto& b : bodies) {
    if (b.wall) {
      out.push_back(b);
      continue;
    }
    const Real size = (b.shape.aabb().hi - b.shape.aabb().lo).norm();
    const Vec2 shift = 1e-4 * size * Vec2(noise(rng), noise(rng));
    const Real turn = 1e-4 * noise(rng);
    std::vector<Vec2> v;
    for (const Vec2& p : b.shape.vertices())
      v.push_back(b.shape.centroid() + rotate(p - b.shape.centroid(), turn) + shift);
    out.push_back({ConvexPolygon(v, "grain"), b.contactAngle, false});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int grains = 300, repeat = 7;
  Real saturation = 0.1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--grains"))
      grains = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--saturation"))
      saturation = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--grains N] [--repeat K] [--saturation S]\n", argv[0]);
      return 2;
    }
  }
  if (grains < 4 || repeat < 1 || !(saturation > 0 && saturation < 1)) {
    std::fprintf(stderr, "bad arguments: grains >= 4, repeat >= 1, 0 < saturation < 1\n");
    return 2;
  }
  const Real size = 1e-4;  // mean grain size [m]
  const auto bodies = bench::randomPacking(grains, size, 1);
  CapillaryOptions options;
  std::vector<double> setup, cold, warm, eval;
  int coldIterations = 0, warmIterations = 0, menisci = 0;
  Real radius = 0;
  std::mt19937 rng(7);
  for (int k = 0; k < repeat; ++k) {
    auto t0 = Clock::now();
    const CapillarySolver solver(bodies, options);
    auto t1 = Clock::now();
    const Real target = saturation * solver.poreArea().value();
    const CapillaryResult res = solver.solveWaterArea(target);
    auto t2 = Clock::now();
    solver.waterAreaAt(res.radius);
    auto t3 = Clock::now();
    const CapillarySolver moved(jiggled(bodies, rng), options);
    const CapillaryResult again = moved.solveWaterArea(target, res.radius);
    auto t4 = Clock::now();
    setup.push_back(ms(t0, t1));
    cold.push_back(ms(t1, t2));
    eval.push_back(ms(t2, t3));
    warm.push_back(ms(t3, t4));
    coldIterations = res.iterations, warmIterations = again.iterations;
    menisci = res.nMenisci, radius = res.radius;
  }
  std::printf("capillary solver, %d grains + 4 walls, Sr = %.2f: r = %.4g m, N = %d menisci\n",
              grains, saturation, radius, menisci);
  report("setup", setup, "");
  report("cold", cold, std::to_string(coldIterations) + " area evaluations");
  report("warm", warm, std::to_string(warmIterations) + " area evaluations, setup included");
  report("eval", eval, "one water-area evaluation");
  return 0;
}
