// SPDX-License-Identifier: MIT
// json_io.hpp: JSON input and output of the capillary CLI.
//
// Input:
//   {"surface_tension": 0.07275,            // Ts [N/m], required, finite > 0
//    "pore_area": 1e-6,                     // [m^2], optional (or null), finite > 0
//    "domain": [[x, y], ...],               // optional (or null), >= 3 points [m]
//    "bodies": [{"vertices": [[x, y], ...], // required, non-empty; convex polygon [m]
//                "contact_angle_deg": 0.0,  // optional (not null), default 0, in [0, 180] degrees
//                "wall": false}]}           // optional (not null), default false
// Unknown keys are errors. Every error is an InputError naming the JSON path and the value, e.g.
// "bodies[3].contact_angle_deg: must be in [0, 180] (got 200)". The non-standard tokens NaN,
// Infinity and -Infinity (as Python's json module writes them) are read so that they are
// reported with their path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capillary/capillary_solver.hpp"

namespace capnmm {

/// What the CLI input file describes.
struct CapillaryInput {
  std::vector<CapillaryBody> bodies;
  CapillaryOptions options;
};

/// Deepest nesting of arrays and objects a JSON file of capnmm may have [-].
constexpr int kMaxJsonNesting = 64;
/// A parser callback that refuses documents nested deeper than kMaxJsonNesting with an
/// InputError naming `source` (deeper documents would overflow the stack of recursive walks).
nlohmann::json::parser_callback_t nestingLimit(const std::string& source);

/// Validates a parsed JSON document; throws InputError naming the path and value.
CapillaryInput capillaryInputFromJson(const nlohmann::json& doc);
/// Parses JSON text; `source` (e.g. the file name) prefixes syntax-error messages.
CapillaryInput parseCapillaryInput(const std::string& text, const std::string& source = "input");
/// Reads and validates an input file; a missing or unreadable file is an InputError too.
CapillaryInput readCapillaryInput(const std::string& path);

/// The result as JSON (keys: radius, suction, water_area, pore_area, saturation, n_menisci, chi,
/// iterations, area_matched, bodies, menisci, water). Throws std::runtime_error naming the field
/// if a value is not finite: NaN and infinity are never written. Keys keep the order above.
nlohmann::ordered_json capillaryResultToJson(const CapillaryResult& result);
/// Inverse of capillaryResultToJson (for tests and post-processing); throws InputError.
CapillaryResult capillaryResultFromJson(const nlohmann::json& doc);

/// Writes `text` to `path` atomically: a temporary file in the same directory, then rename().
/// On failure (std::runtime_error) an existing file at `path` is left untouched.
void writeFileAtomic(const std::string& path, const std::string& text);
/// Serialises the result (fails before touching the file if a value is not finite) and writes
/// it with writeFileAtomic.
void writeCapillaryResult(const std::string& path, const CapillaryResult& result);

}  // namespace capnmm
