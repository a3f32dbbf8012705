// SPDX-License-Identifier: MIT
// bench_nmm.cpp: time per step of a Scene of deformable NMM grains settling in a rigid box.
//
// Run:  build/bin/capnmm_bench_nmm [--grains N] [--steps M] [--repeat K] [--settle S]
//                                  [--spacing H] [--enlarge E] [--dump FILE]
// Builds N convex polygon grains (Voronoi cells of a jittered triangular lattice with edges
// shorter than 0.15 mm removed: mostly 5 or 6 vertices, size ~1 mm; mesh spacing H mm, default
// 0.38: ~20 physical patches each), enlarged by 1 + E (default 1e-4) about their sites so they
// press on each other and on the four fixed rigid walls of their box, under gravity, local
// damping 0.3; runs S steps (the packing relaxes, contacts open and close), then K repetitions
// of M steps, each engine's action timed separately. Prints the cover sizes, the contacts, and
// the median / min / max ms per step in total and per engine. --dump writes every grain's u and
// v (%.17g) after the run, for comparing trajectories before and after a change.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "scene/AabbCollider.hpp"
#include "scene/ForceResetter.hpp"
#include "scene/InteractionLoop.hpp"
#include "scene/NmmIntegrator.hpp"
#include "scene/scene.hpp"
#include "timing_stats.hpp"

namespace {

using namespace capnmm;
using Clock = std::chrono::steady_clock;

constexpr Real kSize = 1e-3;  // lattice pitch = grain size [m]
constexpr Real kE = 1e8;      // Young's modulus of grains and walls [Pa]
constexpr Real kNu = 0.25;    // Poisson's ratio [-]
constexpr Real kRho = 2650;   // density [kg/m^3]
constexpr Real kPhi = 0.5;    // friction angle [rad]

// Contact material of modulus kE and friction angle kPhi.
GrainMat contactMaterial() {
  GrainMat m;
  m.youngModulus = kE;
  m.frictionAngle = kPhi;
  return m;
}

// Axis-aligned rectangle [x0, x1] x [y0, y1] [m].
ConvexPolygon rectangle(Real x0, Real y0, Real x1, Real y1) {
  return ConvexPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, "wall");
}

// The part of ring v on the side (x - m) . n <= 0 of a line (Sutherland-Hodgman, one plane).
std::vector<Vec2> clipHalfPlane(const std::vector<Vec2>& v, const Vec2& m, const Vec2& n) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const Real da = (a - m).dot(n), db = (b - m).dot(n);
    if (da <= 0) out.push_back(a);
    if ((da < 0) != (db < 0) && da != 0 && db != 0) out.push_back(a + da / (da - db) * (b - a));
  }
  return out;
}

// Removes vertices of the convex ring v until no edge is shorter than `shortest` [m] (the second
// end of the shortest edge each time; the ring only shrinks).
void dropShortEdges(std::vector<Vec2>& v, Real shortest) {
  while (v.size() > 3) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if ((v[(i + 1) % v.size()] - v[i]).norm() < (v[(k + 1) % v.size()] - v[k]).norm()) k = i;
    if ((v[(k + 1) % v.size()] - v[k]).norm() >= shortest) return;
    v.erase(v.begin() + static_cast<long>((k + 1) % v.size()));
  }
}

// A dense packing: the Voronoi cells of N sites on a jittered triangular lattice (pitch kSize,
// jitter +-0.25 pitch) filling a box, without edges under 0.15 pitch, each enlarged about its
// site by 1 + enlarge so that neighbours and walls overlap by ~enlarge pitch (a jammed, slightly
// compressed packing), and four fixed rigid walls around the box. Deterministic (seed 1).
// Returns the histogram of vertex counts.
std::vector<int> buildScene(Scene& scene, int grains, Real spacing, Real enlarge) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> jitter(-0.25 * kSize, 0.25 * kSize);
  const int columns = std::max(2, static_cast<int>(std::sqrt(grains)));
  const int rows = (grains + columns - 1) / columns;
  const Real pitch = kSize, rowPitch = kSize * std::sqrt(3.0) / 2;
  const Real width = (columns + 0.5) * pitch, height = rows * rowPitch, t = 0.5 * kSize;
  for (const ConvexPolygon& w :
       {rectangle(-t, -t, width + t, 0), rectangle(-t, height, width + t, height + t),
        rectangle(-t, 0, 0, height), rectangle(width, 0, width + t, height)}) {
    auto b = Body::rigid(w, kRho, contactMaterial(), kBlockAll);
    b->wall = true;
    scene.addBody(b);
  }
  std::vector<Vec2> sites;
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns && static_cast<int>(sites.size()) < grains; ++col)
      sites.emplace_back((col + 0.5 * (row % 2) + 0.5) * pitch + jitter(rng),
                         (row + 0.5) * rowPitch + jitter(rng));
  const ElasticMaterial material(kE, kNu, kRho);
  std::vector<int> sides;
  for (const Vec2& s : sites) {
    std::vector<Vec2> cell = {{0, 0}, {width, 0}, {width, height}, {0, height}};
    for (const Vec2& o : sites)
      if (&o != &s && (o - s).norm() < 2.5 * pitch)
        cell = clipHalfPlane(cell, 0.5 * (s + o), o - s);
    dropShortEdges(cell, 0.15 * pitch);
    for (Vec2& p : cell) p = s + (1 + enlarge) * (p - s);
    const ConvexPolygon shape(cell, "grain");
    if (sides.size() <= shape.size()) sides.resize(shape.size() + 1);
    ++sides[shape.size()];
    scene.addBody(Body::deformable(shape, material, contactMaterial(), spacing));
  }
  return sides;
}

// Closed (non-open) contacts of the last step.
std::size_t closedContacts(const Scene& scene) {
  std::size_t n = 0;
  for (const ContactForce& f : scene.interactions.forces) n += f.state != ContactState::Open;
  return n;
}

// Largest boundary-vertex displacement |x - X| [m] and patch speed [m/s] of the grains.
std::pair<Real, Real> largestMotion(const Scene& scene) {
  Real du = 0, v = 0;
  for (const auto& b : scene.bodies()) {
    if (!b->isDeformable()) continue;
    for (std::size_t i = 0; i < b->current().size(); ++i)
      du = std::max(du, (b->current()[i] - b->reference().vertex(i)).norm());
    const GrainState& s = b->grain().state;
    for (Eigen::Index k = 0; k < s.v.size(); k += 2)
      v = std::max(v, std::hypot(s.v[k], s.v[k + 1]));
  }
  return {du, v};
}

// One line: median, min and max of per-step times t [ms].
void report(const char* name, const std::vector<double>& t, double total) {
  const bench::TimingStats s = bench::timingStats(t);
  std::printf("  %-16s median %8.4f ms/step   min %8.4f   max %8.4f   (%4.1f %%)\n", name, s.median,
              s.min, s.max, 100 * s.median / total);
}

// Writes u and v of every deformable body, one value a line.
void dump(const Scene& scene, const char* path) {
  std::FILE* f = std::fopen(path, "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", path);
    std::exit(1);
  }
  for (const auto& b : scene.bodies()) {
    if (!b->isDeformable()) continue;
    const GrainState& s = b->grain().state;
    for (Eigen::Index k = 0; k < s.u.size(); ++k) std::fprintf(f, "%.17g %.17g\n", s.u[k], s.v[k]);
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  int grains = 300, steps = 100, repeat = 5, settle = 1000;
  Real spacing = 0.38e-3;  // ~20 physical patches per grain
  Real enlarge = 1e-4;
  const char* dumpPath = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--grains"))
      grains = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps"))
      steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--settle"))
      settle = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--spacing"))
      spacing = 1e-3 * std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--enlarge"))
      enlarge = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dump"))
      dumpPath = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: %s [--grains N] [--steps M] [--repeat K] [--settle S] [--spacing H_mm]"
                   " [--enlarge E] [--dump FILE]\n",
                   argv[0]);
      return 2;
    }
  }
  if (grains < 2 || steps < 1 || repeat < 1 || settle < 0 || !(spacing > 0)) {
    std::fprintf(stderr,
                 "bad arguments: grains >= 2, steps >= 1, repeat >= 1, settle >= 0, "
                 "spacing > 0\n");
    return 2;
  }

  Scene scene;
  scene.gravity = Vec2(0, -9.81);
  const auto t0 = Clock::now();
  const std::vector<int> sides = buildScene(scene, grains, spacing, enlarge);
  auto loop = std::make_shared<InteractionLoop>();
  loop->geom.reach = 0.05 * spacing;
  auto integrator = std::make_shared<NmmIntegrator>();
  integrator->damping.localDamping = 0.3;
  scene.engines = {std::make_shared<ForceResetter>(), std::make_shared<AabbCollider>(), loop,
                   integrator};
  CoverCounts counts;
  for (const auto& b : scene.bodies())
    if (b->isDeformable()) counts += b->grain().cover.counts();
  const auto t1 = Clock::now();
  scene.run(settle);
  const auto t2 = Clock::now();
  const Real n = grains;
  std::printf(
      "NMM step: %d grains (+4 fixed walls), spacing %.3g mm, enlarged by %.1e, dt %.3e s, "
      "local damping 0.3\n",
      grains, 1e3 * spacing, enlarge, scene.timeStep());
  std::printf("  per grain: %.1f physical patches, %.1f manifold elements (total %zu, %zu)\n",
              counts.physicalPatches / n, counts.manifoldElements / n, counts.physicalPatches,
              counts.manifoldElements);
  std::printf("  vertices per grain:");
  for (std::size_t k = 0; k < sides.size(); ++k)
    if (sides[k] > 0) std::printf(" %zu: %d", k, sides[k]);
  std::printf("\n  build %.0f ms; settle %d steps %.0f ms (%.3f ms/step)\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count(), settle,
              std::chrono::duration<double, std::milli>(t2 - t1).count(),
              settle > 0 ? std::chrono::duration<double, std::milli>(t2 - t1).count() / settle : 0);

  // Timed: Scene::step with each engine's action timed on its own.
  const std::size_t engines = scene.engines.size();
  std::vector<std::vector<double>> perEngine(engines);
  std::vector<double> total;
  std::vector<double> spent(engines);
  for (int r = 0; r < repeat; ++r) {
    std::fill(spent.begin(), spent.end(), 0);
    const auto s0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
      for (std::size_t e = 0; e < engines; ++e) {
        Engine& engine = *scene.engines[e];
        if (engine.dead || !engine.isActivated(scene)) continue;
        const auto a = Clock::now();
        engine.action(scene);
        spent[e] += std::chrono::duration<double, std::milli>(Clock::now() - a).count();
      }
      scene.time += scene.timeStep();
      ++scene.iter;
    }
    total.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count() / steps);
    for (std::size_t e = 0; e < engines; ++e) perEngine[e].push_back(spent[e] / steps);
  }
  const std::size_t reached = scene.interactions.geoms.size(), closed = closedContacts(scene);
  std::printf(
      "  contacts after settling + timing: %zu vertex-edge within reach, %zu closed (per grain "
      "%.2f, %.2f), %zu candidate pairs\n",
      reached, closed, reached / n, closed / n, scene.interactions.potentialPairs.size());
  std::printf("  %d repeats x %d steps:\n", repeat, steps);
  const double m = bench::timingStats(total).median;
  report("step", total, m);
  for (std::size_t e = 0; e < engines; ++e)
    report(scene.engines[e]->className().c_str(), perEngine[e], m);
  const auto [du, speed] = largestMotion(scene);
  std::printf("  largest boundary displacement %.3e m, patch speed %.3e m/s\n", du, speed);
  std::printf("  unbalanced force %.3e, time %.4e s, iter %ld\n", scene.unbalancedForce, scene.time,
              scene.iter);
  if (dumpPath) dump(scene, dumpPath);
  return 0;
}
