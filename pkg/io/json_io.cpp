// SPDX-License-Identifier: MIT
#include "io/json_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace capnmm {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------------------------------------
// Reading helpers. `path` is the JSON path of the value, e.g. "bodies[3].contact_angle_deg".

// NaN / Infinity / -Infinity are not JSON; they are replaced by this marker object before
// parsing so that the validator can name the field that holds them.
constexpr const char* kNonFiniteKey = "$capnmm_nonfinite";

bool isNonFiniteMarker(const json& v) {
  return v.is_object() && v.size() == 1 && v.contains(kNonFiniteKey);
}

std::string describe(const json& v) {
  if (isNonFiniteMarker(v)) return v.at(kNonFiniteKey).get<std::string>();
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string element(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string rootName(const std::string& path) { return path.empty() ? "input" : path; }

void requireObject(const json& v, const std::string& path) {
  if (!v.is_object() || isNonFiniteMarker(v))
    throw inputError(rootName(path), ": must be a JSON object (got ", describe(v), ")");
}

void checkKeys(const json& obj, const std::string& path, std::initializer_list<const char*> keys) {
  for (const auto& item : obj.items()) {
    bool known = false;
    for (const char* k : keys) known = known || item.key() == k;
    if (!known) {
      std::string allowed;
      for (const char* k : keys) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
      throw inputError(member(path, item.key()), ": unknown key (allowed: ", allowed, ")");
    }
  }
}

Real readNumber(const json& v, const std::string& path) {
  if (isNonFiniteMarker(v))
    throw inputError(path, ": must be a finite number (got ", describe(v), ")");
  if (!v.is_number()) throw inputError(path, ": must be a number (got ", describe(v), ")");
  const Real x = v.get<Real>();
  if (!std::isfinite(x)) throw inputError(path, ": must be a finite number (got ", x, ")");
  return x;
}

Real readPositive(const json& v, const std::string& path) {
  const Real x = readNumber(v, path);
  if (!(x > 0)) throw inputError(path, ": must be > 0 (got ", describe(v), ")");
  return x;
}

int readInt(const json& v, const std::string& path) {
  if (!v.is_number_integer())
    throw inputError(path, ": must be an integer (got ", describe(v), ")");
  return v.get<int>();
}

bool readBool(const json& v, const std::string& path) {
  if (!v.is_boolean()) throw inputError(path, ": must be true or false (got ", describe(v), ")");
  return v.get<bool>();
}

const json& required(const json& obj, const std::string& path, const char* key) {
  if (!obj.contains(key)) throw inputError(member(path, key), ": missing (required)");
  return obj.at(key);
}

/// Present and not null.
bool given(const json& obj, const char* key) { return obj.contains(key) && !obj.at(key).is_null(); }

Vec2 readPoint(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2)
    throw inputError(path, ": must be a point [x, y] (got ", describe(v), ")");
  return Vec2(readNumber(v[0], element(path, 0)), readNumber(v[1], element(path, 1)));
}

std::vector<Vec2> readPoints(const json& v, const std::string& path) {
  if (!v.is_array())
    throw inputError(path, ": must be an array of points [[x, y], ...] (got ", describe(v), ")");
  std::vector<Vec2> points;
  points.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) points.push_back(readPoint(v[i], element(path, i)));
  return points;
}

const json& readArray(const json& v, const std::string& path) {
  if (!v.is_array()) throw inputError(path, ": must be an array (got ", describe(v), ")");
  return v;
}

CapillaryBody readBody(const json& v, std::size_t i) {
  const std::string path = element("bodies", i);
  requireObject(v, path);
  checkKeys(v, path, {"vertices", "contact_angle_deg", "wall"});
  std::vector<Vec2> vertices = readPoints(required(v, path, "vertices"), member(path, "vertices"));
  // No null here: a body of unknown wettability is not one of perfect wetting.
  Real angleDeg = 0;
  if (v.contains("contact_angle_deg")) {
    const std::string p = member(path, "contact_angle_deg");
    angleDeg = readNumber(v.at("contact_angle_deg"), p);
    if (!(angleDeg >= 0 && angleDeg <= 180))
      throw inputError(p, ": must be in [0, 180] (got ", describe(v.at("contact_angle_deg")), ")");
  }
  const bool wall = v.contains("wall") ? readBool(v.at("wall"), member(path, "wall")) : false;
  return CapillaryBody{ConvexPolygon(std::move(vertices), path), angleDeg * kPi / 180, wall};
}

// Replaces the tokens NaN, Infinity and -Infinity outside strings and comments by a marker.
std::string markNonFinite(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const std::size_t n = text.size();
  auto wordAt = [&](std::size_t i, const char* word) {
    const std::size_t len = std::strlen(word);
    if (text.compare(i, len, word) != 0) return false;
    const bool startOk = i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) ||
                                     text[i - 1] == '_' || text[i - 1] == '.');
    const bool endOk = i + len >= n || !(std::isalnum(static_cast<unsigned char>(text[i + len])) ||
                                         text[i + len] == '_');
    return startOk && endOk;
  };
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '"') {  // copy a string literal verbatim
      std::size_t j = i + 1;
      while (j < n && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, n);
      out.append(text, i, j - i);
      i = j;
    } else if (c == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*')) {
      const bool line = text[i + 1] == '/';
      std::size_t j = line ? text.find('\n', i) : text.find("*/", i + 2);
      j = j == std::string::npos ? n : j + (line ? 0 : 2);
      out.append(text, i, j - i);
      i = j;
    } else {
      const char* token = nullptr;
      for (const char* w : {"-Infinity", "Infinity", "NaN"})
        if (!token && wordAt(i, w)) token = w;
      if (token) {
        out += "{\"" + std::string(kNonFiniteKey) + "\":\"" + token + "\"}";
        i += std::strlen(token);
      } else {
        out += c;
        ++i;
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Writing helpers: refuse non-finite values, naming the field.

ojson finite(Real x, const std::string& field) {
  if (!std::isfinite(x)) {
    std::ostringstream os;
    os << "cannot write result: " << field << " is not finite (" << x << ")";
    throw std::runtime_error(os.str());
  }
  return x;
}

ojson point(const Vec2& p, const std::string& field) {
  return ojson::array({finite(p.x(), field + "[0]"), finite(p.y(), field + "[1]")});
}

ojson ring(const Ring& r, const std::string& field) {
  ojson a = ojson::array();
  for (std::size_t i = 0; i < r.size(); ++i) a.push_back(point(r[i], element(field, i)));
  return a;
}

ojson optionalNumber(const std::optional<Real>& x, const std::string& field) {
  return x ? finite(*x, field) : ojson(nullptr);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

CapillaryInput capillaryInputFromJson(const json& doc) {
  requireObject(doc, "");
  checkKeys(doc, "", {"surface_tension", "pore_area", "domain", "bodies"});
  CapillaryInput in;
  in.options.surfaceTension = readPositive(required(doc, "", "surface_tension"), "surface_tension");
  if (given(doc, "pore_area")) in.options.poreArea = readPositive(doc.at("pore_area"), "pore_area");
  if (given(doc, "domain")) {
    Ring domain = readPoints(doc.at("domain"), "domain");
    if (domain.size() < 3)
      throw inputError("domain: must have at least 3 points (got ", domain.size(), ")");
    if (!(std::abs(signedArea(domain)) > 0))
      throw inputError("domain: must enclose a non-zero area (got ", describe(doc.at("domain")),
                       ")");
    in.options.domain = std::move(domain);
  }
  const json& bodies = readArray(required(doc, "", "bodies"), "bodies");
  if (bodies.empty()) throw inputError("bodies: must contain at least one body (got [])");
  in.bodies.reserve(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) in.bodies.push_back(readBody(bodies[i], i));
  return in;
}

nlohmann::json::parser_callback_t nestingLimit(const std::string& source) {
  return [source](int depth, json::parse_event_t, json&) {
    if (depth > kMaxJsonNesting)
      throw inputError(source, ": invalid JSON: arrays and objects nested deeper than ",
                       kMaxJsonNesting, " levels");
    return true;
  };
}

CapillaryInput parseCapillaryInput(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(markNonFinite(text), nestingLimit(source), /*allow_exceptions=*/true,
                      /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    std::string what = e.what();
    const std::size_t cut = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && cut != std::string::npos)
      what = what.substr(cut + 2);
    throw inputError(source, ": invalid JSON: ", what);
  }
  return capillaryInputFromJson(doc);
}

CapillaryInput readCapillaryInput(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw inputError(path, ": cannot read input file (is a directory)");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw inputError(path, ": cannot open input file (", std::strerror(errno), ")");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw inputError(path, ": cannot read input file (", std::strerror(errno), ")");
  return parseCapillaryInput(text.str(), path);
}

ojson capillaryResultToJson(const CapillaryResult& r) {
  ojson out = ojson::object();
  out["radius"] = finite(r.radius, "radius");
  out["suction"] = finite(r.suction, "suction");
  out["water_area"] = finite(r.waterArea, "water_area");
  out["pore_area"] = optionalNumber(r.poreArea, "pore_area");
  out["saturation"] = optionalNumber(r.saturation, "saturation");
  out["n_menisci"] = r.nMenisci;
  out["chi"] = finite(r.chi, "chi");
  out["iterations"] = r.iterations;
  out["area_matched"] = r.areaMatched;
  ojson bodies = ojson::array();
  for (std::size_t i = 0; i < r.bodies.size(); ++i) {
    const BodyCapillaryResult& b = r.bodies[i];
    const std::string f = element("bodies", i) + ".";
    bodies.push_back({{"wetted_length", finite(b.wettedLength, f + "wetted_length")},
                      {"perimeter", finite(b.perimeter, f + "perimeter")},
                      {"force", point(b.force, f + "force")},
                      {"force_suction", point(b.forceSuction, f + "force_suction")},
                      {"force_tension", point(b.forceTension, f + "force_tension")},
                      {"torque", finite(b.torque, f + "torque")},
                      {"n_contact_lines", b.nContactLines}});
  }
  out["bodies"] = std::move(bodies);
  ojson menisci = ojson::array();
  for (std::size_t i = 0; i < r.menisci.size(); ++i) {
    const MeniscusResult& m = r.menisci[i];
    const std::string f = element("menisci", i) + ".";
    menisci.push_back({{"centre", point(m.centre, f + "centre")},
                       {"point1", point(m.point1, f + "point1")},
                       {"point2", point(m.point2, f + "point2")},
                       {"body1", m.body1},
                       {"body2", m.body2},
                       {"sweep", finite(m.sweep, f + "sweep")}});
  }
  out["menisci"] = std::move(menisci);
  ojson water = ojson::array();
  for (std::size_t i = 0; i < r.water.size(); ++i) {
    const WaterPolygon& w = r.water[i];
    const std::string f = element("water", i) + ".";
    ojson holes = ojson::array();
    for (std::size_t k = 0; k < w.holes.size(); ++k)
      holes.push_back(ring(w.holes[k], element(f + "holes", k)));
    water.push_back({{"outer", ring(w.outer, f + "outer")}, {"holes", std::move(holes)}});
  }
  out["water"] = std::move(water);
  const ForceBalance& b = r.balance;
  out["balance"] = {{"net_force", point(b.netForce, "balance.net_force")},
                    {"net_torque", finite(b.netTorque, "balance.net_torque")},
                    {"relative_force", finite(b.relativeForce, "balance.relative_force")},
                    {"relative_torque", finite(b.relativeTorque, "balance.relative_torque")},
                    {"closed_chains", b.closedChains},
                    {"closure_force", finite(b.closureForce, "balance.closure_force")}};
  return out;
}

CapillaryResult capillaryResultFromJson(const json& doc) {
  requireObject(doc, "");
  CapillaryResult r;
  r.radius = readNumber(required(doc, "", "radius"), "radius");
  r.suction = readNumber(required(doc, "", "suction"), "suction");
  r.waterArea = readNumber(required(doc, "", "water_area"), "water_area");
  if (given(doc, "pore_area")) r.poreArea = readNumber(doc.at("pore_area"), "pore_area");
  if (given(doc, "saturation")) r.saturation = readNumber(doc.at("saturation"), "saturation");
  r.nMenisci = readInt(required(doc, "", "n_menisci"), "n_menisci");
  r.chi = readNumber(required(doc, "", "chi"), "chi");
  r.iterations = readInt(required(doc, "", "iterations"), "iterations");
  r.areaMatched = readBool(required(doc, "", "area_matched"), "area_matched");
  const json& bodies = readArray(required(doc, "", "bodies"), "bodies");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string p = element("bodies", i);
    const json& b = bodies[i];
    requireObject(b, p);
    BodyCapillaryResult out;
    out.wettedLength = readNumber(required(b, p, "wetted_length"), member(p, "wetted_length"));
    out.perimeter = readNumber(required(b, p, "perimeter"), member(p, "perimeter"));
    out.force = readPoint(required(b, p, "force"), member(p, "force"));
    out.forceSuction = readPoint(required(b, p, "force_suction"), member(p, "force_suction"));
    out.forceTension = readPoint(required(b, p, "force_tension"), member(p, "force_tension"));
    out.torque = readNumber(required(b, p, "torque"), member(p, "torque"));
    out.nContactLines = readInt(required(b, p, "n_contact_lines"), member(p, "n_contact_lines"));
    r.bodies.push_back(out);
  }
  const json& menisci = readArray(required(doc, "", "menisci"), "menisci");
  for (std::size_t i = 0; i < menisci.size(); ++i) {
    const std::string p = element("menisci", i);
    const json& m = menisci[i];
    requireObject(m, p);
    MeniscusResult out;
    out.centre = readPoint(required(m, p, "centre"), member(p, "centre"));
    out.point1 = readPoint(required(m, p, "point1"), member(p, "point1"));
    out.point2 = readPoint(required(m, p, "point2"), member(p, "point2"));
    out.body1 = readInt(required(m, p, "body1"), member(p, "body1"));
    out.body2 = readInt(required(m, p, "body2"), member(p, "body2"));
    out.sweep = readNumber(required(m, p, "sweep"), member(p, "sweep"));
    r.menisci.push_back(out);
  }
  const json& water = readArray(required(doc, "", "water"), "water");
  for (std::size_t i = 0; i < water.size(); ++i) {
    const std::string p = element("water", i);
    const json& w = water[i];
    requireObject(w, p);
    WaterPolygon out;
    out.outer = readPoints(required(w, p, "outer"), member(p, "outer"));
    const json& holes = readArray(required(w, p, "holes"), member(p, "holes"));
    for (std::size_t k = 0; k < holes.size(); ++k)
      out.holes.push_back(readPoints(holes[k], element(member(p, "holes"), k)));
    r.water.push_back(std::move(out));
  }
  const json& balance = required(doc, "", "balance");
  requireObject(balance, "balance");
  ForceBalance& b = r.balance;
  b.netForce = readPoint(required(balance, "balance", "net_force"), "balance.net_force");
  b.netTorque = readNumber(required(balance, "balance", "net_torque"), "balance.net_torque");
  b.relativeForce =
      readNumber(required(balance, "balance", "relative_force"), "balance.relative_force");
  b.relativeTorque =
      readNumber(required(balance, "balance", "relative_torque"), "balance.relative_torque");
  b.closedChains = readInt(required(balance, "balance", "closed_chains"), "balance.closed_chains");
  b.closureForce =
      readNumber(required(balance, "balance", "closure_force"), "balance.closure_force");
  return r;
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  auto fail = [&](const std::string& what, int err) {
    throw std::runtime_error(path + ": " + what + " (" + std::strerror(err) + ")");
  };
  const fs::path target(path);
  if (target.filename().empty()) fail("not a file name", EISDIR);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail("cannot create a temporary file in '" + dir.string() + "'", errno);
  auto abandon = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(what, err);
  };
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) abandon("cannot set permissions of the temporary file");
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon("cannot write the temporary file");
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("cannot flush the temporary file");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("cannot close the temporary file", err);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail("cannot replace the output file", err);
  }
}

void writeCapillaryResult(const std::string& path, const CapillaryResult& result) {
  writeFileAtomic(path, capillaryResultToJson(result).dump(2) + "\n");
}

}  // namespace capnmm
