// SPDX-License-Identifier: MIT
// bench_coupled.cpp: cost of one coupled step (ForceResetter, AabbCollider, InteractionLoop,
// CapillaryEngine, NmmIntegrator) and the capillary engine's share, for two scenes.
//
// Run:  build/bin/capnmm_bench_coupled [--scene case2|packing|both] [--steps M] [--repeat K]
//                                      [--settle S] [--saturation SR]
//   case2   - 16 regular 36-gon NMM grains (R = 10 um) in a 4x4 square arrangement, turned by
//             5 deg so that neighbours touch flat edge to flat edge, filling the inside of a
//             rigid, dry, frictionless shear box (six rectangles, outer 0.15 mm x 0.09 mm);
//             water: the solve at r = 0.2 R.
//   packing - 17 x 18 = 306 36-gon NMM grains of circumradius 0.45 to 0.5 of the lattice pitch
//             2R on a square lattice jittered by +-0.05 pitch, each as large as its target size,
//             its already placed neighbours and the walls allow (many touch, gaps up to ~0.4 R), in
//             a box of four dry rigid walls; water: the solve at Sr = SR (default 0.10).
// Mesh spacing R/3, contact reach h/20, E = 2e11 Pa, nu = 0.3, rho = 3000, friction 25 deg,
// contact angle 0, local damping 0.3, gravity, automatic dt. For each scene, the engine list
// without water (mechanics alone) and with a CapillaryEngine holding the water area of its
// first solve (conserveWater) or at that solve's suction, updating every step and every 10
// steps. Each configuration is built afresh, runs S steps (the first solve among them), then
// K repetitions of M steps with timingEnabled; prints the median / min / max ms per step, the
// capillary engine's ms per step and its share of the step, the mechanical engines' sum and
// the capillary ms per solve, each as wall time (Engine::execTime) and as CPU time (std::clock,
// which other loads on a shared machine do not inflate), and the solver alone on the first
// configuration: setup (overlap check, void, pore cells) and one solve at the first radius.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "scene/AabbCollider.hpp"
#include "scene/CapillaryEngine.hpp"
#include "scene/ForceResetter.hpp"
#include "scene/InteractionLoop.hpp"
#include "scene/NmmIntegrator.hpp"
#include "scene/scene.hpp"
#include "timing_stats.hpp"

namespace {

using namespace capnmm;
using Clock = std::chrono::steady_clock;

constexpr Real kR = 1e-5;              // grain (circum)radius scale [m]
constexpr Real kSpacing = kR / 3;      // cover spacing h [m]
constexpr Real kE = 2e11;              // Young's modulus of grains and walls [Pa]
constexpr Real kPhi = 25 * kPi / 180;  // grain friction angle [rad]
constexpr Real kTs = 0.07275;          // surface tension [N/m]
constexpr Real kTurn = 5 * kPi / 180;  // 36-gon turn: edge normals along x and y [rad]
constexpr Real kWallDensity = 9000;    // rigid box [kg/m^3]

ConvexPolygon rectangle(Real x0, Real y0, Real x1, Real y1) {
  return ConvexPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, "wall");
}

// A regular 36-gon of circumradius r about c, vertex 0 at angle `turn`.
ConvexPolygon gon36(const Vec2& c, Real r, Real turn) {
  std::vector<Vec2> v;
  for (int i = 0; i < 36; ++i) v.push_back(c + r * unitAt(turn + 2 * kPi * i / 36));
  return ConvexPolygon(v, "grain");
}

void addGrain(Scene& scene, const ConvexPolygon& shape) {
  GrainMat contact;
  contact.youngModulus = kE;
  contact.frictionAngle = kPhi;
  auto b = Body::deformable(shape, ElasticMaterial(kE, 0.3, 3000), contact, kSpacing);
  b->contactAngle = 0;
  scene.addBody(b);
}

// A fixed, dry (theta = pi), frictionless rigid wall.
void addWall(Scene& scene, const ConvexPolygon& shape) {
  GrainMat contact;
  contact.youngModulus = kE;
  contact.frictionAngle = 0;
  auto b = Body::rigid(shape, kWallDensity, contact, kBlockAll);
  b->wall = true;
  b->contactAngle = kPi;
  scene.addBody(b);
}

// Case 2: the 4x4 grains fill the inner square [0, 8a]^2 (a = R cos 5 deg) of a shear box split
// at mid-height: bottom plate, top plate, and a left and a right wall for each half. Returns
// the porosity (void / inner area).
Real buildCase2(Scene& scene) {
  const Real a = kR * std::cos(kTurn), inner = 8 * a;
  const Real side = 0.5 * (0.15e-3 - inner), cap = 0.5 * (0.09e-3 - inner);
  addWall(scene, rectangle(-side, -cap, inner + side, 0));
  addWall(scene, rectangle(-side, inner, inner + side, inner + cap));
  for (Real y0 : {Real(0), 4 * a}) {
    addWall(scene, rectangle(-side, y0, 0, y0 + 4 * a));
    addWall(scene, rectangle(inner, y0, inner + side, y0 + 4 * a));
  }
  Real solid = 0;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const ConvexPolygon shape = gon36({(2 * col + 1) * a, (2 * row + 1) * a}, kR, kTurn);
      solid += shape.area();
      addGrain(scene, shape);
    }
  return 1 - solid / (inner * inner);
}

// The porous packing: returns its porosity (void / inner box area).
Real buildPacking(Scene& scene) {
  constexpr int kColumns = 17, kRows = 18;
  const Real pitch = 2 * kR, width = kColumns * pitch, height = kRows * pitch, t = kR;
  addWall(scene, rectangle(-t, -t, width + t, 0));
  addWall(scene, rectangle(-t, height, width + t, height + t));
  addWall(scene, rectangle(-t, 0, 0, height));
  addWall(scene, rectangle(width, 0, width + t, height));
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> unit(0, 1);
  std::vector<Vec2> centres;
  std::vector<Real> radii;
  Real solid = 0;
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kColumns; ++col) {
      const Vec2 c((col + 0.5 + 0.1 * (unit(rng) - 0.5)) * pitch,
                   (row + 0.5 + 0.1 * (unit(rng) - 0.5)) * pitch);
      // The 36-gon lies inside its circumcircle: circles that do not overlap keep it apart.
      Real r = 0.5 * pitch * (0.9 + 0.1 * unit(rng));
      r = std::min({r, c.x(), width - c.x(), c.y(), height - c.y()});
      for (std::size_t j = 0; j < centres.size(); ++j)
        r = std::min(r, (c - centres[j]).norm() - radii[j]);
      centres.push_back(c);
      radii.push_back(r);
      const ConvexPolygon shape = gon36(c, r, 2 * kPi * unit(rng));
      solid += shape.area();
      addGrain(scene, shape);
    }
  return 1 - solid / (width * height);
}

enum class Water { None, Held, Suction };

struct Config {
  Water water;
  long period;
  const char* name;
};

// Per step [ms]: wall and CPU time of the step, the capillary engine and the mechanical engines;
// per solve [ms]: the capillary engine's wall and CPU time.
struct Timing {
  std::vector<double> step, cpu, capillary, capillaryCpu, mechanics, mechanicsCpu, perSolve,
      perSolveCpu;
};

// Process CPU time [ms] (single thread: this thread's; unaffected by other loads on the machine).
double cpuMs() { return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Runs an engine in its place and adds the CPU time of its actions to `cpu` [ms].
class CpuTimed : public Engine {
 public:
  explicit CpuTimed(std::shared_ptr<Engine> inner) : inner_(std::move(inner)) {}
  void action(Scene& scene) override {
    const double c0 = cpuMs();
    inner_->action(scene);
    cpu += cpuMs() - c0;
  }
  std::string className() const override { return inner_->className(); }
  double cpu = 0;

 private:
  std::shared_ptr<Engine> inner_;
};

double median(const std::vector<double>& t) { return bench::timingStats(t).median; }

void line(const char* name, const std::vector<double>& t, double reference) {
  const bench::TimingStats s = bench::timingStats(t);
  std::printf("    %-22s median %9.4f ms   min %9.4f   max %9.4f", name, s.median, s.min, s.max);
  if (reference > 0) std::printf("   (%5.1f %% of the step)", 100 * s.median / reference);
  std::printf("\n");
}

// The scene's bodies as the CapillaryEngine hands them to the solver.
std::vector<CapillaryBody> capillaryBodies(const Scene& scene) {
  std::vector<CapillaryBody> bodies;
  for (const auto& b : scene.bodies())
    bodies.push_back({ConvexPolygon(b->current(), "body"), b->contactAngle, b->wall});
  return bodies;
}

// The meniscus radius of the first solve: 0.2 R for Case 2, Sr = saturation for the packing.
Real firstRadius(const Scene& scene, bool case2, Real saturation) {
  if (case2) return 0.2 * kR;
  const CapillarySolver solver(capillaryBodies(scene), CapillaryOptions{});
  return solver.solveWaterArea(saturation * solver.poreArea().value()).radius;
}

// The solver alone on the scene's present bodies, CPU time: setup (a CapillarySolver: overlap
// check, void, pore cells) and a solve at radius r, `repeat` times.
void timeSolver(const Scene& scene, Real r, int repeat) {
  std::vector<double> setup, solve;
  for (int k = 0; k < repeat; ++k) {
    const double c0 = cpuMs();
    const CapillarySolver solver(capillaryBodies(scene), CapillaryOptions{});
    const double c1 = cpuMs();
    solver.solveRadius(r);
    setup.push_back(c1 - c0);
    solve.push_back(cpuMs() - c1);
  }
  std::printf("  solver alone (CPU time, median of %d): setup %.3f ms, solve at r %.3f ms\n",
              repeat, median(setup), median(solve));
}

void runScene(bool case2, int steps, int repeat, int settle, Real saturation) {
  const Config configs[] = {{Water::None, 1, "mechanics alone"},
                            {Water::Held, 1, "held water, every step"},
                            {Water::Held, 10, "held water, every 10"},
                            {Water::Suction, 1, "suction, every step"},
                            {Water::Suction, 10, "suction, every 10"}};
  Real r0 = 0;
  for (const Config& config : configs) {
    Scene scene;
    scene.gravity = Vec2(0, -9.81);
    const auto b0 = Clock::now();
    const Real porosity = case2 ? buildCase2(scene) : buildPacking(scene);
    if (r0 == 0) r0 = firstRadius(scene, case2, saturation);
    auto loop = std::make_shared<InteractionLoop>();
    loop->geom.reach = 0.05 * kSpacing;
    auto integrator = std::make_shared<NmmIntegrator>();
    integrator->damping.localDamping = 0.3;
    scene.engines = {std::make_shared<ForceResetter>(), std::make_shared<AabbCollider>(), loop,
                     integrator};
    std::shared_ptr<CapillaryEngine> cap;
    std::shared_ptr<CpuTimed> timedCap;
    if (config.water != Water::None) {
      cap = std::make_shared<CapillaryEngine>();
      cap->options.surfaceTension = kTs;
      cap->updatePeriod = config.period;
      if (config.water == Water::Held) {
        cap->radius = r0;
        cap->conserveWater = true;
      } else {
        cap->suction = kTs / r0;
      }
      timedCap = std::make_shared<CpuTimed>(cap);
      scene.engines.insert(scene.engines.end() - 1, timedCap);
    }
    const double build = std::chrono::duration<double, std::milli>(Clock::now() - b0).count();
    scene.run(settle);
    if (&config == &configs[0]) {
      CoverCounts counts;
      int grains = 0;
      for (const auto& b : scene.bodies())
        if (b->isDeformable()) counts += b->grain().cover.counts(), ++grains;
      std::printf(
          "%s: %d grains + %zu rigid walls, h = R/3 = %.3g um, reach %.3g um, dt %.3e s, "
          "build %.0f ms\n",
          case2 ? "Case 2" : "Packing", grains, scene.bodies().size() - grains, 1e6 * kSpacing,
          1e6 * loop->geom.reach, scene.timeStep(), build);
      std::printf("  per grain %.1f physical patches, %.1f manifold elements",
                  Real(counts.physicalPatches) / grains, Real(counts.manifoldElements) / grains);
      std::printf("; porosity %.3f; first solve at r = %.4g R\n", porosity, r0 / kR);
      timeSolver(scene, r0, repeat);
    }
    Timing t;
    scene.timingEnabled = true;
    for (int k = 0; k < repeat; ++k) {
      for (auto& e : scene.engines) e->execTime = 0, e->execCount = 0;
      if (timedCap) timedCap->cpu = 0;
      const long solves = cap ? cap->updates() : 0;
      const auto s0 = Clock::now();
      const double c0 = cpuMs();
      for (int i = 0; i < steps; ++i) scene.step();
      t.cpu.push_back((cpuMs() - c0) / steps);
      t.step.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count() /
                       steps);
      double mech = 0;
      for (const auto& e : scene.engines)
        if (e != timedCap) mech += 1e-6 * e->execTime / steps;
      t.mechanics.push_back(mech);
      const double capCpu = timedCap ? timedCap->cpu : 0;
      t.mechanicsCpu.push_back(t.cpu.back() - capCpu / steps);
      if (!cap) continue;
      const long solved = cap->updates() - solves;
      t.capillary.push_back(1e-6 * timedCap->execTime / steps);
      t.capillaryCpu.push_back(capCpu / steps);
      t.perSolve.push_back(1e-6 * timedCap->execTime / solved);
      t.perSolveCpu.push_back(capCpu / solved);
    }
    std::printf("  %s:\n", config.name);
    const double step = median(t.step), cpu = median(t.cpu);
    line("step", t.step, 0);
    line("step, CPU time", t.cpu, 0);
    line("mechanical engines", t.mechanics, step);
    line("mechanical, CPU time", t.mechanicsCpu, cpu);
    if (cap) {
      line("CapillaryEngine", t.capillary, step);
      line("CapillaryEngine, CPU", t.capillaryCpu, cpu);
      line("CapillaryEngine/solve", t.perSolve, 0);
      line("  the same, CPU time", t.perSolveCpu, 0);
      const CapillaryResult& r = *cap->result();
      std::printf(
          "    water: r = %.4g R, Sr = %.4f, %d menisci, %d evaluations in the last solve; %ld "
          "solves\n",
          r.radius / kR, r.saturation.value_or(0), r.nMenisci, r.iterations, cap->updates());
    }
    std::size_t closed = 0;
    for (const ContactForce& f : scene.interactions.forces) closed += f.state != ContactState::Open;
    std::printf("    contacts within reach %zu, closed %zu, candidate pairs %zu\n",
                scene.interactions.geoms.size(), closed, scene.interactions.potentialPairs.size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "both";
  int steps = 20, repeat = 5, settle = 10;
  Real saturation = 0.10;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scene"))
      which = argv[i + 1];
    else if (!std::strcmp(argv[i], "--steps"))
      steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--settle"))
      settle = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--saturation"))
      saturation = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "usage: %s [--scene case2|packing|both] [--steps M] [--repeat K] [--settle S]"
                   " [--saturation SR]\n",
                   argv[0]);
      return 2;
    }
  }
  if (steps < 1 || repeat < 1 || settle < 1 || !(saturation > 0 && saturation < 1) ||
      (which != "case2" && which != "packing" && which != "both")) {
    std::fprintf(stderr,
                 "bad arguments: scene case2, packing or both; steps >= 1, repeat >= 1, "
                 "settle >= 1, 0 < saturation < 1\n");
    return 2;
  }
  std::printf("%d repeats x %d steps after %d settling steps, single thread\n", repeat, steps,
              settle);
  if (which != "packing") runScene(true, steps, repeat, settle, saturation);
  if (which != "case2") runScene(false, steps, repeat, settle, saturation);
  return 0;
}
