// SPDX-License-Identifier: MIT
#include "cli_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/errors.hpp"

namespace capnmm::cli {

namespace {

// A strictly positive, finite number given to `option`.
Real positiveNumber(const std::string& option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const Real x = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0')
    throw inputError(option, ": must be a number (got '", text, "')");
  if (!std::isfinite(x) || errno == ERANGE)
    throw inputError(option, ": must be a finite number (got '", text, "')");
  if (!(x > 0)) throw inputError(option, ": must be > 0 (got ", text, ")");
  return x;
}

const char* controlName(Control c) {
  switch (c) {
    case Control::Radius:
      return "--radius";
    case Control::Suction:
      return "--suction";
    case Control::WaterArea:
      return "--water-area";
  }
  return "?";
}

CapillaryArgs parseCapillary(const std::vector<std::string>& args) {
  CapillaryArgs out;
  std::vector<Control> controls;
  bool haveOutput = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    bool inlineValue = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      inlineValue = true;
    }
    auto takeValue = [&]() -> std::string {
      if (inlineValue) return value;
      if (i + 1 >= args.size()) throw inputError(arg, ": missing value");
      return args[++i];
    };
    if (arg == "--radius" || arg == "--suction" || arg == "--water-area") {
      const Control c = arg == "--radius"    ? Control::Radius
                        : arg == "--suction" ? Control::Suction
                                             : Control::WaterArea;
      out.target = positiveNumber(arg, takeValue());
      out.control = c;
      controls.push_back(c);
    } else if (arg == "--guess-radius") {
      if (out.guessRadius) throw inputError("--guess-radius: given more than once");
      out.guessRadius = positiveNumber(arg, takeValue());
    } else if (arg == "-o" || arg == "--output") {
      if (haveOutput) throw inputError(arg, ": given more than once");
      out.output = takeValue();
      if (out.output.empty()) throw inputError(arg, ": must be a file name (got '')");
      haveOutput = true;
    } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
      throw inputError(arg, ": unknown option");
    } else if (out.input.empty()) {
      out.input = arg;
    } else {
      throw inputError("unexpected argument '", arg, "' (input file is already '", out.input, "')");
    }
  }
  if (out.input.empty()) throw inputError("IN.json: missing input file");
  if (controls.size() != 1) {
    std::string got;
    for (Control c : controls) got += (got.empty() ? "" : " and ") + std::string(controlName(c));
    throw inputError("exactly one of --radius, --suction, --water-area is required (got ",
                     got.empty() ? "none" : got, ")");
  }
  if (out.guessRadius && out.control != Control::WaterArea)
    throw inputError("--guess-radius: only used with --water-area");
  if (!haveOutput) throw inputError("-o: missing output file (-o OUT.json)");
  return out;
}

}  // namespace

std::string usage() {
  return "Usage:\n"
         "  capnmm capillary IN.json (--radius R | --suction S | --water-area A)\n"
         "                   [--guess-radius R] -o OUT.json\n"
         "  capnmm --help | --version\n"
         "\n"
         "Capillary water on convex polygon bodies (2D, SI units, per unit thickness).\n"
         "Exactly one control:\n"
         "  --radius R        meniscus radius r [m]\n"
         "  --suction S       matric suction Sm = Ts / r [Pa]\n"
         "  --water-area A    water area [m^2] (volume-controlled; r found by a root search)\n"
         "  --guess-radius R  starting radius [m] for --water-area\n"
         "  -o, --output F    result JSON, written atomically\n"
         "\n"
         "IN.json: {\"surface_tension\": 0.07275, \"pore_area\": 1e-6 (optional),\n"
         "          \"domain\": [[x, y], ...] (optional),\n"
         "          \"bodies\": [{\"vertices\": [[x, y], ...], \"contact_angle_deg\": 0,"
         " \"wall\": false}]}\n"
         "\n"
         "Exit codes: 0 success, 2 bad usage or bad input, 1 other failure.\n";
}

Args parseArgs(int argc, const char* const* argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  Args out;
  if (args.empty()) throw inputError("missing command (try 'capnmm --help')");
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") return out;
  if (first == "--version" || first == "-V") {
    if (args.size() > 1) throw inputError("--version: takes no arguments");
    out.command = Args::Command::Version;
    return out;
  }
  if (first != "capillary") throw inputError("unknown command '", first, "' (try 'capnmm --help')");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") return out;
  out.command = Args::Command::Capillary;
  out.capillary = parseCapillary(rest);
  return out;
}

}  // namespace capnmm::cli
