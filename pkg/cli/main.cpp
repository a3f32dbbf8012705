// SPDX-License-Identifier: MIT
// capnmm command-line interface. Exit codes: 0 success, 2 bad usage or input, 1 other failure.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "capillary/capillary_solver.hpp"
#include "cli_args.hpp"
#include "core/errors.hpp"
#include "io/json_io.hpp"

#ifndef CAPNMM_VERSION
#define CAPNMM_VERSION "unknown"
#endif

namespace {

using namespace capnmm;

// Fails before the (possibly long) solve if the result could not be written.
void checkOutputPath(const cli::CapillaryArgs& a) {
  namespace fs = std::filesystem;
  const fs::path out(a.output);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw inputError("-o ", a.output, ": directory '", dir.string(), "' does not exist");
  if (fs::is_directory(out, ec)) throw inputError("-o ", a.output, ": is a directory");
  if (fs::exists(out, ec) && fs::equivalent(out, a.input, ec))
    throw inputError("-o ", a.output, ": would overwrite the input file");
}

int runCapillary(const cli::CapillaryArgs& a) {
  CapillaryInput input = readCapillaryInput(a.input);
  checkOutputPath(a);
  const CapillarySolver solver(std::move(input.bodies), input.options);
  CapillaryResult r;
  switch (a.control) {
    case cli::Control::Radius:
      r = solver.solveRadius(a.target);
      break;
    case cli::Control::Suction:
      r = solver.solveSuction(a.target);
      break;
    case cli::Control::WaterArea:
      r = solver.solveWaterArea(a.target, a.guessRadius);
      break;
  }
  writeCapillaryResult(a.output, r);
  std::string sr = "n/a";
  if (r.saturation) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", *r.saturation);
    sr = buf;
  }
  std::printf(
      "r = %.6g m, Sm = %.6g Pa, water area = %.6g m^2, Sr = %s, N = %d, chi = %.6g, "
      "iterations = %d%s\n",
      r.radius, r.suction, r.waterArea, sr.c_str(), r.nMenisci, r.chi, r.iterations,
      r.areaMatched ? "" : " (target water area not matched: it lies in a jump of area(r))");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const cli::Args args = cli::parseArgs(argc, argv);
    switch (args.command) {
      case cli::Args::Command::Help:
        std::cout << cli::usage();
        return 0;
      case cli::Args::Command::Version:
        std::cout << "capnmm " CAPNMM_VERSION "\n";
        return 0;
      case cli::Args::Command::Capillary:
        return runCapillary(args.capillary);
    }
  } catch (const capnmm::InputError& e) {
    std::cerr << "capnmm: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "capnmm: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
