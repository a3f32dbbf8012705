// SPDX-License-Identifier: MIT
// cli_args.hpp: command-line parsing of the capnmm CLI. Usage errors are InputErrors (exit 2).
#pragma once

#include <optional>
#include <string>

#include "core/math.hpp"

namespace capnmm::cli {

/// Which quantity a capillary run holds fixed.
enum class Control { Radius, Suction, WaterArea };

/// `capnmm capillary IN.json (--radius R | --suction S | --water-area A) [--guess-radius R]
/// -o OUT.json`
struct CapillaryArgs {
  std::string input;
  std::string output;
  Control control = Control::Radius;
  Real target = 0;  ///< r [m], Sm [Pa] or water area [m^2], depending on `control`
  std::optional<Real> guessRadius;
};

struct Args {
  enum class Command { Help, Version, Capillary } command = Command::Help;
  CapillaryArgs capillary;
};

/// Parses argv; throws InputError naming the option and value on bad usage.
Args parseArgs(int argc, const char* const* argv);

/// The --help text.
std::string usage();

}  // namespace capnmm::cli
